ascendo_test(test_core_scalar SOURCES core/test_scalar.cpp)
ascendo_test(test_core_orbit SOURCES core/test_orbit.cpp)
ascendo_test(test_core_root_find SOURCES core/test_root_find.cpp)
ascendo_test(test_core_files SOURCES core/test_files.cpp)
