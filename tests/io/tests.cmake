# Case files under hostile input (include/ascendo/io/case_file.hpp): nesting and
# length limits before the TOML parser, file types, contents never quoted, ranges.
ascendo_test(test_io_case_file_limits SOURCES io/test_case_file_limits.cpp LIBS ascendo::io)
# JSON and TOML documents of results (include/ascendo/io/simulation_json.hpp,
# sizing_json.hpp, vehicle_toml.hpp): units, independent recomputation, round trip.
ascendo_test(test_io_simulation_json SOURCES io/test_simulation_json.cpp LIBS ascendo::io)
ascendo_test(test_io_sizing_json SOURCES io/test_sizing_json.cpp LIBS ascendo::io)
ascendo_test(test_io_vehicle_toml SOURCES io/test_vehicle_toml.cpp LIBS ascendo::io)
# The exponential atmosphere's reference density, scale height and temperature as
# [models] keys: the density law flown, refusal with other models, ranges.
ascendo_test(test_io_case_exponential_atmosphere SOURCES io/test_case_exponential_atmosphere.cpp LIBS ascendo::io)
# Data and fits found wherever the program runs (include/ascendo/io/data_path.hpp,
# optimiser_fits.hpp): the search order, the user cache, fits made on first use.
ascendo_test(test_io_optimiser_fits SOURCES io/test_optimiser_fits.cpp LIBS ascendo::io ascendo::fit)
