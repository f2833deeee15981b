ascendo_test(test_core_scalar SOURCES core/test_scalar.cpp)
ascendo_test(test_core_orbit SOURCES core/test_orbit.cpp)
ascendo_test(test_core_root_find SOURCES core/test_root_find.cpp)
ascendo_test(test_core_constants SOURCES core/test_constants.cpp LIBS ascendo::io)
ascendo_test(test_core_fnv1a SOURCES core/test_fnv1a.cpp)
# Numbers as text and their strict reading: include/ascendo/core/numbers.hpp
ascendo_test(test_core_numbers SOURCES core/test_numbers.cpp)
ascendo_test(test_core_files SOURCES core/test_files.cpp)
# Frames at headings other than 45°, and great-circle angles: include/ascendo/core/frames.hpp
ascendo_test(test_core_frames SOURCES core/test_frames.cpp)
# Clamped cubic B-spline evaluator shared by the smooth models: include/ascendo/core/bspline.hpp
ascendo_test(test_core_bspline SOURCES core/test_bspline.cpp LIBS Ceres::ceres)

# The folders of include/ascendo/ form layers (core < environment, vehicle < dynamics, fit
# < sim < opt < io); a header includes only lower layers, so the folder graph is acyclic.
find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
add_test(NAME include_layers
  COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_include_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME include_layers_checker_self_test
  COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/test_check_include_layers.py)
set_tests_properties(include_layers include_layers_checker_self_test PROPERTIES LABELS layers)
# Error messages, kinds and the internal check: include/ascendo/core/error.hpp
ascendo_test(test_core_error SOURCES core/test_error.cpp)
# The UTC epoch of a launch (flight.launch_epoch_utc, --epoch): include/ascendo/core/epoch.hpp
ascendo_test(test_core_epoch SOURCES core/test_epoch.cpp)
