# Command-line tests: each runs the built `ascendo` executable (path passed as
# ASCENDO_CLI) and checks its exit status and output.
if(TARGET ascendo_cli)
  # `ascendo size`
  ascendo_test(test_apps_size SOURCES apps/test_cmd_size.cpp
    LIBS nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
  target_compile_definitions(test_apps_size PRIVATE ASCENDO_CLI="$<TARGET_FILE:ascendo_cli>")
  add_dependencies(test_apps_size ascendo_cli)
endif()

# `ascendo simulate` on bad case files: a message naming the file and key, exit
# status 2, and no output files.
if(TARGET ascendo_cli)
  set(_cases ${CMAKE_CURRENT_LIST_DIR}/../data/cases)
  set(_out ${PROJECT_BINARY_DIR}/cli-test-out)
  function(ascendo_cli_case name file regex)
    add_test(NAME cli_simulate_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;${_cases}/${file};--csv;${_out}/${name}"
        -DRC=2 "-DREGEX=${regex}" -DABSENT=${_out}/${name}
        -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  endfunction()
  ascendo_cli_case(unknown_key bad_unknown_key.toml "bad_unknown_key.toml: vehicle.payload_mass: unknown key")
  ascendo_cli_case(missing_field bad_missing_field.toml "bad_missing_field.toml: vehicle.stages.1..structure_kg: missing required key")
  ascendo_cli_case(wrong_type bad_wrong_type.toml "bad_wrong_type.toml: vehicle.stages.0..burn_time_s: expected a number, found a string")
  ascendo_cli_case(negative_mass bad_negative_mass.toml "bad_negative_mass.toml: vehicle.stages.1..propellant_kg: must be positive")
  ascendo_cli_case(zero_burn_time bad_zero_burn_time.toml "bad_zero_burn_time.toml: vehicle.stages.2..burn_time_s: must be positive")
  ascendo_cli_case(low_thrust bad_low_thrust.toml "bad_low_thrust.toml: vehicle.stages.0.: lift-off thrust-to-weight ratio is 0.847")
  ascendo_cli_case(no_orbit bad_no_orbit.toml "bad_no_orbit.toml: vehicle: does not reach orbit")
  ascendo_cli_case(syntax bad_syntax.toml "bad_syntax.toml: line [0-9]+, column [0-9]+: TOML syntax error")
  ascendo_cli_case(missing_file no_such_case.toml "no_such_case.toml: cannot open the case file")
  ascendo_cli_case(booster_timeline bad_booster_timeline.toml
    "bad_booster_timeline.toml: vehicle.boosters.1..burn_time_s: the group burns out at 145 s")
  # A vehicle with strap-on boosters: the JSON lists each group and where it falls.
  add_test(NAME cli_simulate_boosters_json
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml;--json" -DRC=0
      "-DREGEX=\"boosters\": \\[.*\"name\": \"air-lit\"" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_simulate_default_json
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;--json" -DRC=0
      "-DREGEX=\"inertial_flight_angle_deg\"" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_sweep_bad_range
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;sweep;--azimuths;90:0:15" -DRC=2
      "-DREGEX=--azimuths: expected START:STOP:STEP" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()
# `ascendo optimize`: the default case solves and is re-flown; bad options exit 2,
# a solve stopped by the iteration limit exits 3.
if(TARGET ascendo_cli)
  set(_fits ${PROJECT_SOURCE_DIR}/data/fits)
  add_test(NAME cli_optimize_default_json
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--json;--fits;${_fits}" -DRC=0
      "-DREGEX=\"resimulated\".*\"status\": \"solved\"" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_segments
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--segments;1;--fits;${_fits}" -DRC=2
      "-DREGEX=--segments: must be at least 2" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_hessian
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--hessian;bfgs;--fits;${_fits}" -DRC=2
      "-DREGEX=--hessian: expected exact or lbfgs" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # Strap-on boosters to a five-element elliptic orbit from Andøya, maximum payload.
  add_test(NAME cli_optimize_boosters_five_elements
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml;--json;--fits;${_fits};--maximize;payload;--allow-yaw;--target;perigee_km=250;--target;apogee_km=800;--target;inclination_deg=89.8;--target;raan_deg=15.2;--target;arg_perigee_deg=120" -DRC=0
      "-DREGEX=\"payload_kg\": 2[0-9][0-9]\\..*\"status\": \"solved\"" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # Stage 2 cut off early into a circular orbit the full burns overshoot: its burn
  # (188.44 s in full) must end before 188 s.
  add_test(NAME cli_optimize_middle_stage_cutoff
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--json;--fits;${_fits};--target;circular_km=271.56;--cutoff;2=20" -DRC=0
      "-DREGEX=\"stage_burn_s\": \\[[^0-9]*[0-9.]+,[^0-9]*1([0-7][0-9]|8[0-7])\\.[0-9]+,.*\"status\": \"solved\"" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_cutoff_stage
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--fits;${_fits};--target;circular_km=300;--cutoff;4=20" -DRC=2
      "-DREGEX=--cutoff: no stage 4 .the vehicle has 3." -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_cutoff_syntax
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--fits;${_fits};--target;circular_km=300;--cutoff;2=abc" -DRC=2
      "-DREGEX=--cutoff: expected STAGE=MIN_S" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_not_solved
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--max-iterations;2;--fits;${_fits}" -DRC=3
      "-DREGEX=status: maximum iterations|solve failed" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()

if(TARGET ascendo_cli)
  add_test(NAME cli_size_feeds_simulate
    COMMAND ${CMAKE_COMMAND} -DASCENDO=$<TARGET_FILE:ascendo_cli> -DWORK=${PROJECT_BINARY_DIR}/cli-test-out/size
      -P ${CMAKE_CURRENT_LIST_DIR}/size_feeds_simulate.cmake)
  add_test(NAME cli_simulate_vehicle_file_rejects_other_tables
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;--vehicle;${CMAKE_CURRENT_LIST_DIR}/../data/cases/good_paper.toml"
      -DRC=2 "-DREGEX=good_paper.toml: case: a vehicle file holds only the .vehicle. table"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()

if(TARGET ascendo_cli)
  add_test(NAME cli_simulate_nan_azimuth
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;--azimuth;nan" -DRC=2
      "-DREGEX=--azimuth: must be a finite number" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_simulate_csv_into_a_file
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;--csv;${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake"
      -DRC=2 "-DREGEX=cannot create the output directory" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()

if(TARGET ascendo_cli)
  foreach(_bad "45,nan" "0:90:15abc" "44.95,45")
    string(MAKE_C_IDENTIFIER "${_bad}" _id)
    add_test(NAME cli_sweep_rejects_${_id}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;sweep;--azimuths;${_bad}" -DRC=2
        "-DREGEX=command line: --azimuths" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  endforeach()
endif()
include(${CMAKE_CURRENT_LIST_DIR}/orbit_json.cmake)
