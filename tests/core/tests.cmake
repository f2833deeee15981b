ascendo_test(test_core_scalar SOURCES core/test_scalar.cpp)
ascendo_test(test_core_orbit SOURCES core/test_orbit.cpp)
ascendo_test(test_core_root_find SOURCES core/test_root_find.cpp)
# Frames at headings other than 45°, and great-circle angles: include/ascendo/core/frames.hpp
ascendo_test(test_core_frames SOURCES core/test_frames.cpp)
