# ascendo::mpi (-DASCENDO_WITH_MPI=ON): samples over the ranks of an MPI communicator,
# consumed on rank 0 in index order. MPI's C interface (Debian libopenmpi-dev) is public:
# include/ascendo/mpi/sample_executor.hpp takes an MPI_Comm. No other target sees it;
# include/ascendo/mpi/world.hpp offers the executor without <mpi.h>. Not part of
# ascendo::ascendo, so that MPI reaches only the programs that link ascendo::mpi.
option(ASCENDO_WITH_MPI "Build ascendo::mpi, the sample executor over MPI" OFF)
if(ASCENDO_WITH_MPI)
  # The C interface from C++, compiled without the deprecated C++ bindings' declarations.
  set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "")
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_package(Threads REQUIRED)
  ascendo_library(ascendo_mpi mpi
    SOURCES
      ${PROJECT_SOURCE_DIR}/src/mpi/sample_block.cpp
      ${PROJECT_SOURCE_DIR}/src/mpi/sample_executor.cpp
      ${PROJECT_SOURCE_DIR}/src/mpi/world.cpp
    PUBLIC MPI::MPI_CXX Threads::Threads)
  # For front ends built with and without it: #if ASCENDO_WITH_MPI.
  target_compile_definitions(ascendo_mpi INTERFACE ASCENDO_WITH_MPI=1)
  message(STATUS "ascendo: MPI ${MPI_CXX_VERSION} (${MPI_CXX_LIBRARIES}): ascendo::mpi")
endif()
