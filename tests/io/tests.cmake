# Case files under hostile input (include/ascendo/io/case_file.hpp): nesting and
# length limits before the TOML parser, file types, contents never quoted, ranges.
ascendo_test(test_io_case_file_limits SOURCES io/test_case_file_limits.cpp LIBS ascendo::io)
# The exponential atmosphere's reference density, scale height and temperature as
# [models] keys: the density law flown, refusal with other models, ranges.
ascendo_test(test_io_case_exponential_atmosphere SOURCES io/test_case_exponential_atmosphere.cpp LIBS ascendo::io)
