# The sample executor over MPI (include/ascendo/mpi/sample_executor.hpp, world.hpp,
# sample_block.hpp), in a build with -DASCENDO_WITH_MPI=ON only.
if(TARGET ascendo_mpi)
  # In one process (MPI_COMM_WORLD of one rank): threads, order, failures, arguments.
  ascendo_test(test_mpi_sample_executor SOURCES mpi/test_sample_executor.cpp LIBS ascendo::mpi)
  # Under mpiexec with 1, 2 and 3 ranks against a plain loop, and failures on either rank.
  # OpenMPI as root (containers, CI), over shared memory only (no network), more ranks
  # than cores; the variables mean nothing to other MPI implementations.
  add_executable(mpi_sample_stream mpi/mpi_sample_stream.cpp)
  target_link_libraries(mpi_sample_stream PRIVATE ascendo::mpi)
  target_compile_options(mpi_sample_stream PRIVATE ${ASCENDO_WARNING_FLAGS})
  set(_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl=self,vader"
    "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
  foreach(scenario IN ITEMS determinism failure)
    add_test(NAME mpi_sample_stream_${scenario}
      COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DNP_FLAG=${MPIEXEC_NUMPROC_FLAG}
        -DPROG=$<TARGET_FILE:mpi_sample_stream> -DDIR=${PROJECT_BINARY_DIR}/mpi-stream-${scenario}
        -DSCENARIO=${scenario} -P ${CMAKE_CURRENT_LIST_DIR}/run_mpi_stream.cmake)
    set_tests_properties(mpi_sample_stream_${scenario} PROPERTIES ENVIRONMENT "${_mpi_env}" LABELS mpi TIMEOUT 300)
  endforeach()
endif()
# The installed package (tests/install): find_package(ascendo) finds MPI and exports
# ascendo::mpi; a consumer runs the executor on one rank.
if(TARGET ascendo_mpi AND TEST install_tree)
  add_test(NAME install_consumer_mpi
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE=${CMAKE_CURRENT_LIST_DIR}/consumer
      -DBUILD=${PROJECT_BINARY_DIR}/install-consumer-mpi
      -DPREFIX=${PROJECT_BINARY_DIR}/install-test
      -DGENERATOR=${CMAKE_GENERATOR}
      -DCOMPILER=${CMAKE_CXX_COMPILER}
      "-DSANITIZE=${ASCENDO_SANITIZE}"
      -P ${PROJECT_SOURCE_DIR}/tests/install/run_consumer.cmake)
  set_tests_properties(install_consumer_mpi PROPERTIES FIXTURES_REQUIRED ascendo_installed
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl=self,vader"
    LABELS mpi PASS_REGULAR_EXPRESSION "consumer ok")
endif()
