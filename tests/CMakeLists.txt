find_package(GTest REQUIRED)
include(GoogleTest)

# ascendo_test(NAME SOURCES a.cpp [b.cpp] LIBS ascendo::sim ...)
function(ascendo_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ascendo::core ${ARG_LIBS} GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${ASCENDO_WARNING_FLAGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ASCENDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ASCENDO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# One file of test definitions per area; each mirrors include/ascendo/<area>/.
include(core/tests.cmake)
include(environment/tests.cmake OPTIONAL)
include(vehicle/tests.cmake OPTIONAL)
include(dynamics/tests.cmake OPTIONAL)
include(sim/tests.cmake OPTIONAL)
include(opt/tests.cmake OPTIONAL)
include(fit/tests.cmake OPTIONAL)
include(io/tests.cmake OPTIONAL)
include(apps/tests.cmake OPTIONAL)
include(install/tests.cmake OPTIONAL)
include(plot/tests.cmake OPTIONAL)
include(golden/tests.cmake)
include(reference/tests.cmake OPTIONAL)
include(fuzz/tests.cmake OPTIONAL)
include(mpi/tests.cmake OPTIONAL)
include(python/tests.cmake OPTIONAL)

# Every public header maps to the tests that check it (tests/README.md).
find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
add_test(NAME check_test_map
  COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_test_map.py ${PROJECT_SOURCE_DIR})
add_test(NAME check_test_map_self_test
  COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/test_check_test_map.py)
set_tests_properties(check_test_map check_test_map_self_test PROPERTIES LABELS layers)
