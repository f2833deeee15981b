ascendo_test(test_sim_simulator SOURCES sim/test_simulator.cpp LIBS ascendo::io ascendo::sim)
ascendo_test(test_sim_boosters SOURCES sim/test_boosters.cpp LIBS ascendo::io ascendo::sim)
