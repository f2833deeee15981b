ascendo_library(ascendo_sim sim
  SOURCES
    ${PROJECT_SOURCE_DIR}/src/sim/ode_integrator.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/simulator.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/calibration.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/geodesy.cpp
  PRIVATE
    PkgConfig::GEOGRAPHICLIB
    SUNDIALS::cvode_shared SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunnonlinsolfixedpoint_shared)
# 1: CVODE Adams on the fixed-size N_Vector (checked again in the source against
# SUNDIALS_VERSION_MAJOR/MINOR); 0: on SUNDIALS' serial vector.
set_property(TARGET ascendo_sim APPEND PROPERTY COMPILE_DEFINITIONS
  ASCENDO_FIXED_NVECTOR=$<BOOL:${ASCENDO_FIXED_NVECTOR_ACTIVE}>)
target_link_libraries(ascendo_all INTERFACE ascendo::sim)
