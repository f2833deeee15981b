ascendo_test(test_sim_simulator SOURCES sim/test_simulator.cpp LIBS ascendo::io ascendo::sim)
ascendo_test(test_sim_boosters SOURCES sim/test_boosters.cpp LIBS ascendo::io ascendo::sim)
ascendo_test(test_sim_fixed_nvector SOURCES sim/test_fixed_nvector.cpp LIBS ascendo::sim SUNDIALS::nvecserial_shared)
target_include_directories(test_sim_fixed_nvector PRIVATE ${PROJECT_SOURCE_DIR}/src)
