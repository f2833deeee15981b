# Threads: the sample executor; Random123 (header-only, librandom123-dev): the
# counter-based generator of the dispersions, private to src/sim/dispersion.cpp.
find_package(Threads REQUIRED)
find_path(ASCENDO_RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
ascendo_library(ascendo_sim sim
  SOURCES
    ${PROJECT_SOURCE_DIR}/src/sim/ode_integrator.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/simulator.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/calibration.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/geodesy.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/sample_executor.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/dispersion.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/dispersion_statistics.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/dispersion_run.cpp
  PRIVATE
    Threads::Threads
    PkgConfig::GEOGRAPHICLIB
    SUNDIALS::cvode_shared SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunnonlinsolfixedpoint_shared)
# 1: CVODE Adams on the fixed-size N_Vector (checked again in the source against
# SUNDIALS_VERSION_MAJOR/MINOR); 0: on SUNDIALS' serial vector.
set_property(TARGET ascendo_sim APPEND PROPERTY COMPILE_DEFINITIONS
  ASCENDO_FIXED_NVECTOR=$<BOOL:${ASCENDO_FIXED_NVECTOR_ACTIVE}>)
target_include_directories(ascendo_sim SYSTEM PRIVATE ${ASCENDO_RANDOM123_INCLUDE_DIR})
target_link_libraries(ascendo_all INTERFACE ascendo::sim)
