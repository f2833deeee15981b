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
