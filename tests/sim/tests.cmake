ascendo_test(test_sim_simulator SOURCES sim/test_simulator.cpp LIBS ascendo::io ascendo::sim)
ascendo_test(test_sim_boosters SOURCES sim/test_boosters.cpp LIBS ascendo::io ascendo::sim)
# Throttled burns and jettisons in flight: include/ascendo/vehicle/vehicle.hpp
ascendo_test(test_sim_engine_flight SOURCES sim/test_engine_flight.cpp LIBS ascendo::io ascendo::sim)
ascendo_test(test_sim_restart SOURCES sim/test_restart.cpp LIBS ascendo::io ascendo::sim)
# Jettisoned bodies followed to impact: the drag-free one on its Kepler ellipse, the
# draggy one against RK4 with its own drag; outputs and keys (vehicle/vehicle.hpp).
ascendo_test(test_sim_jettison_bodies SOURCES sim/test_jettison_bodies.cpp LIBS ascendo::io ascendo::sim)
# Required fields of a mission: include/ascendo/sim/mission.hpp
ascendo_test(test_sim_mission SOURCES sim/test_mission.cpp LIBS ascendo::io ascendo::sim)
# The fixed-size N_Vector against the installed serial vector, where it is compiled in
# (SUNDIALS 6.4 and ASCENDO_FIXED_NVECTOR=ON; see the top-level CMakeLists.txt).
if(ASCENDO_FIXED_NVECTOR_ACTIVE)
  ascendo_test(test_sim_fixed_nvector SOURCES sim/test_fixed_nvector.cpp LIBS ascendo::sim SUNDIALS::nvecserial_shared)
  target_include_directories(test_sim_fixed_nvector PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()
ascendo_test(test_sim_calibration_failure SOURCES sim/test_calibration_failure.cpp LIBS ascendo::io ascendo::sim)
ascendo_test(test_sim_calibration SOURCES sim/test_calibration.cpp LIBS ascendo::io ascendo::sim)
ascendo_test(test_sim_flight_outcome SOURCES sim/test_flight_outcome.cpp LIBS ascendo::io ascendo::sim)

# The fallback of other SUNDIALS releases, in every build: the simulator's and the
# case reader's translation units compiled a second time, into this test alone, with
# ASCENDO_FIXED_NVECTOR=0 (CVODE Adams on N_VNew_Serial). It links no ascendo::sim or
# ascendo::io, so no symbol exists twice.
set(ASCENDO_FALLBACK_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/serial_fallback/embedded_data.cpp)
add_custom_command(
  OUTPUT ${ASCENDO_FALLBACK_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ASCENDO_FALLBACK_EMBEDDED}
    -DROOT=${PROJECT_SOURCE_DIR} "-DFILES=${ASCENDO_EMBEDDED_LIST}"
    -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${ASCENDO_EMBEDDED_DEPENDS} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding data files for test_sim_serial_fallback" VERBATIM)
ascendo_test(test_sim_serial_fallback
  SOURCES sim/test_serial_fallback.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/ode_integrator.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/simulator.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/calibration.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/geodesy.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/dispersion.cpp
    ${PROJECT_SOURCE_DIR}/src/io/case_file.cpp
    ${PROJECT_SOURCE_DIR}/src/io/case_keys.cpp
    ${PROJECT_SOURCE_DIR}/src/io/toml_limits.cpp
    ${PROJECT_SOURCE_DIR}/src/io/table_csv.cpp
    ${PROJECT_SOURCE_DIR}/src/io/oem.cpp
    ${ASCENDO_FALLBACK_EMBEDDED}
  LIBS ascendo::fit_models tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
    SUNDIALS::cvode_shared SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunnonlinsolfixedpoint_shared PkgConfig::GEOGRAPHICLIB)
target_include_directories(test_sim_serial_fallback PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(test_sim_serial_fallback PRIVATE ASCENDO_FIXED_NVECTOR=0)
# The tests' reference integrator against closed forms: include/ascendo/sim/runge_kutta.hpp
ascendo_test(test_sim_runge_kutta SOURCES sim/test_runge_kutta.cpp)
# Geodesy on the WGS 84 ellipsoid against GeographicLib and its published examples:
# include/ascendo/sim/geodesy.hpp, include/ascendo/core/geodetic.hpp
ascendo_test(test_sim_geodesy SOURCES sim/test_geodesy.cpp LIBS ascendo::sim PkgConfig::GEOGRAPHICLIB)
# The Earth's shape in the simulator (earth.shape, site.height_m): include/ascendo/sim/mission.hpp
ascendo_test(test_sim_earth_shape SOURCES sim/test_earth_shape.cpp LIBS ascendo::io ascendo::sim)
# Dispersions, the ordered thread executor and the streaming statistics:
# include/ascendo/sim/dispersion.hpp, sample_executor.hpp, dispersion_statistics.hpp
ascendo_test(test_sim_dispersion SOURCES sim/test_dispersion.cpp LIBS ascendo::io ascendo::sim)
# Dispersed quantities inside the force model and the steering law (Cd by Mach range,
# density error correlated in altitude, gravity-turn pitch bias): include/ascendo/sim/dispersion.hpp
ascendo_test(test_sim_dispersion_models SOURCES sim/test_dispersion_models.cpp LIBS ascendo::io ascendo::sim)
# Winds in the simulator: calm = still air, the drift of a falling stage against a
# first-order estimate, the stage-1 impact downwind, max q with a wind.
ascendo_test(test_sim_winds SOURCES sim/test_winds.cpp LIBS ascendo::io ascendo::sim)
# Steering tables: a tabulated gravity turn re-flown, interpolation and ends, bad tables.
ascendo_test(test_sim_steering_table SOURCES sim/test_steering_table.cpp LIBS ascendo::io ascendo::sim PkgConfig::GEOGRAPHICLIB)
