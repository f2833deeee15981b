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
# Trajectory exports (include/ascendo/io/oem.hpp, kml.hpp) and flight.launch_epoch_utc:
# UTC through a leap second, the GCRF rotation against the CIP series and the ERA,
# OEM layout, KML split at the 180° meridian.
# The launch epoch in the flight (earth_rotation_angle_rad, set_launch_epoch): ERA
# against SOFA's test value and the IERS formula, the RAAN shifted by the ERA alone,
# the OEM the same with and without the tie, bad epochs named by their key.
ascendo_test(test_io_oem SOURCES io/test_oem.cpp LIBS ascendo::io ascendo::sim)
if(TARGET ascendo_cli)
  # optimize --epoch is checked before anything is solved, naming the option.
  add_test(NAME optimize_bad_epoch
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--epoch;2027-13-01T00:00:00Z"
      -DRC=2 "-DREGEX=command line: --epoch: not a UTC epoch.*month 13"
      -P ${PROJECT_SOURCE_DIR}/tests/apps/cli_expect.cmake)
endif()
# simulate --csv --oem --kml on the paper case: the OEM read by ccsds-ndm and its states
# checked against the CSV's turned into GCRF independently; the KML read by xml.etree
# (tools/plot/requirements.txt lists ccsds-ndm and pyerfa).
if(ASCENDO_HAVE_ERFA)
  find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
  add_test(NAME exports_oem_kml
    COMMAND ${ASCENDO_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR}/test_exports.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(exports_oem_kml PROPERTIES
    ENVIRONMENT "ASCENDO=$<TARGET_FILE:ascendo_cli>" LABELS exports TIMEOUT 600)
elseif(TARGET ascendo_cli)
  # Without ERFA, --oem is refused before the flight, naming what is missing.
  add_test(NAME exports_oem_without_erfa
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;--epoch;2027-03-21T12:00:00Z;--oem;${PROJECT_BINARY_DIR}/no-erfa/x.oem;--csv;${PROJECT_BINARY_DIR}/no-erfa/csv"
      -DRC=2 "-DREGEX=command line: --oem: this build of ascendo has no ERFA" -DABSENT=${PROJECT_BINARY_DIR}/no-erfa
      -P ${PROJECT_SOURCE_DIR}/tests/apps/cli_expect.cmake)
  set_tests_properties(exports_oem_without_erfa PROPERTIES LABELS exports)
endif()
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
      ${PROJECT_SOURCE_DIR}/data/cases/mahia_two_stage.toml
      ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou.toml
      ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou_restart.toml)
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
# Impact footprints as KML (include/ascendo/io/footprint_kml.hpp): ellipse outlines on
# the sphere against the polar equation by haversine, the 180° cut, the readers' checks.
ascendo_test(test_io_footprint_kml SOURCES io/test_footprint_kml.cpp LIBS ascendo::io)
# Dispersion runs of the paper case, their JSON and CSV, the territory polygons:
# include/ascendo/sim/dispersion_run.hpp, io/dispersion_json.hpp, io/territories.hpp
ascendo_test(test_io_dispersion_run SOURCES io/test_dispersion_run.cpp LIBS ascendo::io ascendo::sim)
# A whole dispersion run of a case, its files against its parts: include/ascendo/io/dispersion_study.hpp
ascendo_test(test_io_dispersion_study SOURCES io/test_dispersion_study.cpp LIBS ascendo::io ascendo::sim)
# Restarts the model cannot fly (Stage::restart_cutoff_s): on a solid stage, after a
# negative coast, at a cut-off that is not a number. Exit status 2, the file and the
# key named, no output.
if(TARGET ascendo_cli)
  foreach(bad solid negative_coast nan)
    if(bad STREQUAL "solid")
      set(key "vehicle.stages.1..restart_cutoff_s: a solid stage")
    elseif(bad STREQUAL "negative_coast")
      set(key "vehicle.stages.1..restart_coast_s.0.: must lie in")
    else()
      set(key "vehicle.stages.1..restart_cutoff_s.0.")
    endif()
    add_test(NAME cli_simulate_bad_restart_${bad}
      COMMAND ${CMAKE_COMMAND}
        "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;${CMAKE_CURRENT_LIST_DIR}/../data/cases/bad_restart_${bad}.toml;--csv;${PROJECT_BINARY_DIR}/cli-test-out/bad_restart_${bad}"
        -DRC=2 "-DREGEX=bad_restart_${bad}.toml: ${key}"
        -DABSENT=${PROJECT_BINARY_DIR}/cli-test-out/bad_restart_${bad} -P ${CMAKE_CURRENT_LIST_DIR}/../apps/cli_expect.cmake)
  endforeach()
endif()
