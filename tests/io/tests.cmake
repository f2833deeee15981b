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
# The key table of the case format (include/ascendo/io/case_keys.hpp) against the
# reader: the bounds it enforces, the defaults it flies, the format version.
ascendo_test(test_io_case_keys SOURCES io/test_case_keys.cpp LIBS ascendo::io)
if(TARGET ascendo_cli)
  find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
  # Every key the reader accepts is in docs/case-file.md and the schema, with the
  # same type, unit, default, range; neither lists a key the reader refuses.
  add_test(NAME case_file_doc_matches_reader
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_case_doc.py
      --ascendo $<TARGET_FILE:ascendo_cli> --doc ${PROJECT_SOURCE_DIR}/docs/case-file.md)
  # The shipped cases validate against the schema (jsonschema); broken copies are
  # refused by both the schema and the reader.
  add_test(NAME case_file_schema_validates_cases
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/validate_cases_schema.py
      --ascendo $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml
      ${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml
      ${PROJECT_SOURCE_DIR}/data/cases/mahia_two_stage.toml)
endif()
# A case for another version of the format: the file, the key, the value and the
# version read are named, exit status 2, no output.
if(TARGET ascendo_cli)
  add_test(NAME cli_simulate_unknown_format
    COMMAND ${CMAKE_COMMAND}
      "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;${CMAKE_CURRENT_LIST_DIR}/../data/cases/bad_format.toml;--csv;${PROJECT_BINARY_DIR}/cli-test-out/bad_format"
      -DRC=2 "-DREGEX=bad_format.toml: format: unsupported case format \"ascendo-case/2\" .this version of ascendo reads \"ascendo-case/1\"."
      -DABSENT=${PROJECT_BINARY_DIR}/cli-test-out/bad_format -P ${CMAKE_CURRENT_LIST_DIR}/../apps/cli_expect.cmake)
endif()
