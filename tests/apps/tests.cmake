# Command-line tests: each runs the built `ascendo` executable (path passed as
# ASCENDO_CLI) and checks its exit status and output.
if(TARGET ascendo_cli)
  # `ascendo size`
  ascendo_test(test_apps_size SOURCES apps/test_cmd_size.cpp
    LIBS nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
  target_compile_definitions(test_apps_size PRIVATE ASCENDO_CLI="$<TARGET_FILE:ascendo_cli>")
  add_dependencies(test_apps_size ascendo_cli)
endif()

# ascendo_cli_json(NAME ARGS arg... EXPECT "PATH=VALUE~TOL"|"PATH==TEXT" ...): run
# `ascendo ARGS`, parse its JSON and compare the values (tests/apps/cli_json_check.py).
# Each caller says where its tolerances come from.
if(TARGET ascendo_cli)
  find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
  set(ASCENDO_CLI_JSON_CHECK ${CMAKE_CURRENT_LIST_DIR}/cli_json_check.py)
  function(ascendo_cli_json name)
    cmake_parse_arguments(A "" "" "ARGS;EXPECT" ${ARGN})
    set(_expect)
    foreach(_e IN LISTS A_EXPECT)
      list(APPEND _expect --expect "${_e}")
    endforeach()
    add_test(NAME ${name}
      COMMAND ${ASCENDO_PYTHON} ${ASCENDO_CLI_JSON_CHECK} ${_expect} -- $<TARGET_FILE:ascendo_cli> ${A_ARGS})
  endfunction()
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
  ascendo_cli_case(syntax bad_syntax.toml "bad_syntax.toml: line [0-9]+, column [0-9]+: TOML syntax error")
  ascendo_cli_case(missing_file no_such_case.toml "no_such_case.toml: cannot open the case file")
  ascendo_cli_case(booster_timeline bad_booster_timeline.toml
    "bad_booster_timeline.toml: vehicle.boosters.1..burn_time_s: the group burns out at 145 s")
  # A vehicle with strap-on boosters: the JSON lists each group and where it falls.
  add_test(NAME cli_simulate_boosters_json
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml;--json" -DRC=0
      "-DREGEX=\"boosters\": \\[.*\"name\": \"air-lit\"" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # The paper case's injection, orbit, q_max and stage-2 impact (docs/reproduction.md,
  # "The flight"). Tolerance: 2 x the integrator's own error at the case's tolerances
  # (rtol 1e-9, atol 1 mm, 1 um/s, 10 g), measured as the change when the case is flown
  # at rtol 1e-12 with atol 1000 x smaller (the converged row of the tolerance study):
  # r 1.31 m, V 3.9 mm/s, flight angle 4.7e-5 deg, a 5.4 m, i 1.9e-6 deg, q_max
  # 0.010 Pa, stage-2 impact 1.2 ms and 2e-7 deg (stage 1). The paper's inclination
  # formula is closed-form: rounding only.
  ascendo_cli_json(cli_simulate_default_json ARGS simulate --json EXPECT
    "reached_orbit==true"
    "injection.r_km=6649.700000~0.0027"
    "injection.inertial_speed_mps=8110.70554~0.008"
    "injection.inertial_flight_angle_deg=88.028583~1.0e-4"
    "orbit.a_km=7367.6145~0.011"
    "orbit.inclination_deg=38.625673~4e-6"
    "orbit.paper_inclination_deg=46.25008962~1e-8"
    "max_q.q_pa=35599.809~0.02"
    "stages[0].impact.latitude_deg=15.1952402~4e-7"
    "stages[1].impact.t_s=785.16819~0.0024")
  # Flights that do not reach orbit are results (exit 0): the payload's impact where
  # the trajectory CSV ends, and every azimuth of a sweep with its outcome
  # (tests/apps/check_outcome.py). The paper's vehicle reaches orbit towards the east
  # and not towards the west: the default case's sweep holds both.
  set(_check_outcome ${CMAKE_CURRENT_LIST_DIR}/check_outcome.py)
  add_test(NAME cli_simulate_suborbital
    COMMAND ${ASCENDO_PYTHON} ${_check_outcome} simulate $<TARGET_FILE:ascendo_cli> ${_cases}/suborbital_payload.toml
      ${_out})
  add_test(NAME cli_sweep_suborbital_keeps_every_row
    COMMAND ${ASCENDO_PYTHON} ${_check_outcome} sweep $<TARGET_FILE:ascendo_cli> ${_cases}/suborbital_payload.toml
      0:330:30 12)
  add_test(NAME cli_sweep_mixed_outcomes_keeps_every_row
    COMMAND ${ASCENDO_PYTHON} ${_check_outcome} sweep $<TARGET_FILE:ascendo_cli> - 0:330:30 12)
  add_test(NAME cli_simulate_escape
    COMMAND ${ASCENDO_PYTHON} ${_check_outcome} escape $<TARGET_FILE:ascendo_cli> ${_cases}/escape_light_payload.toml)
  add_test(NAME cli_sweep_bad_range
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;sweep;--azimuths;90:0:15" -DRC=2
      "-DREGEX=--azimuths: expected START:STOP:STEP" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()
# `ascendo optimize`: the default case solves and is re-flown; bad options exit 2,
# a solve stopped by the iteration limit exits 3.
if(TARGET ascendo_cli)
  set(_fits ${PROJECT_SOURCE_DIR}/data/fits)
  # The minimum-steering solve to Table 3 and its CVODE re-flight (docs/reproduction.md,
  # "Optimised pitch program", 20 segments). Tolerances: 2 x the change when the case
  # (start state, solve and re-flight) is run at rtol 1e-12 with atol 1000 x smaller:
  # J 9.8e-8, re-flown r 4.2e-5 km, V 7.5e-6 m/s, angle 9.4e-7 deg; no less than
  # Ipopt's tol (1e-8 in canonical units: 6.4e-5 km, 7.9e-5 m/s) for the values the
  # injection constraints fix. The collocation orbit follows from those: a to 1 m.
  # The structural pattern reaches the dense blocks' answer (tests/golden: objective
  # 1.7555706534323496, at the same iterates) and the re-flight verifies it.
  ascendo_cli_json(cli_optimize_structural_sparsity ARGS optimize --json --fits ${_fits} --sparsity structural EXPECT
    "status==solved"
    "objective=1.7555706534323496~2e-9"
    "injection.r_km=6649.7~1e-4"
    "injection.inertial_speed_mps=8041.57~1e-4")
  # The compressed transcription (midpoint states eliminated) is the same program: the
  # separated form's answer to its tolerance (1.7555706526 against ...34, 14 iterations
  # against 15), re-flown and verified.
  ascendo_cli_json(cli_optimize_compressed ARGS optimize --json --fits ${_fits} --transcription compressed
    --sparsity structural EXPECT
    "status==solved"
    "transcription==compressed"
    "objective=1.7555706534323496~2e-9"
    "injection.r_km=6649.7~1e-4"
    "injection.inertial_speed_mps=8041.57~1e-4"
    "resimulated.injection.r_km=6649.680141~1e-4"
    "resimulated.injection.inertial_speed_mps=8041.558448~2e-5")
  # A payload map in the compressed form: the separated form's payloads (268.82798138 and
  # 233.08384900 kg from lift-off at 300 and 350 km) to 1e-6 kg, every point verified.
  ascendo_cli_json(cli_payload_map_compressed ARGS payload-map --json --fits ${_fits} --altitudes-km 300:350:50
    --steer-from liftoff --transcription compressed --sparsity structural --no-progress EXPECT
    "points[0].status==solved"
    "points[1].status==solved"
    "points[0].payload_kg=268.82798138~1e-6"
    "points[1].payload_kg=233.08384900~1e-6")
  # Radau collocation (3 points per segment, 20 segments per burn, 61 points against the
  # Hermite–Simpson program's 41): the same optimum to the two discretisations' error
  # (1.7551901 against 1.7555707; 1.755504 with 160 Hermite–Simpson segments), the
  # injection constraints to Ipopt's tolerance and the re-flight within 50 m and 5 cm/s
  # (19 m, 3.3 cm/s measured).
  ascendo_cli_json(cli_optimize_radau ARGS optimize --json --fits ${_fits} --collocation radau EXPECT
    "status==solved"
    "collocation==radau"
    "radau_points=3~0"
    "objective=1.7555706534323496~5e-4"
    "injection.r_km=6649.7~1e-4"
    "injection.inertial_speed_mps=8041.57~1e-4"
    "resimulated.injection.r_km=6649.7~0.05"
    "resimulated.injection.inertial_speed_mps=8041.57~0.05")
  # Refined to --mesh-tol 1e-8 from 10 Radau segments per burn, the re-flown injection
  # agrees with the collocation's to 1 m and 1 mm/s (0.13 m, 0.10 mm/s measured).
  ascendo_cli_json(cli_optimize_radau_mesh_tol ARGS optimize --json --fits ${_fits} --collocation radau --segments 10
    --mesh-tol 1e-8 EXPECT
    "status==solved"
    "mesh.tolerance_met==true"
    "mesh.reflight_injection_difference.position_m<1"
    "mesh.reflight_injection_difference.velocity_mps<0.001")
  # A payload map after the kick on Radau segments: the Hermite–Simpson map's payloads
  # (266.4598 and 231.1316 kg at 300 and 350 km) to 0.1 kg (0.031, 0.016 kg measured).
  ascendo_cli_json(cli_payload_map_radau ARGS payload-map --json --fits ${_fits} --altitudes-km 300:350:50
    --collocation radau --no-progress EXPECT
    "points[0].status==solved"
    "points[1].status==solved"
    "points[0].payload_kg=266.4598~0.1"
    "points[1].payload_kg=231.1316~0.1")
  # Careless Radau options exit 2 naming the option (or the program option).
  add_test(NAME cli_optimize_bad_collocation
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--collocation;gauss;--fits;${_fits}" -DRC=2
      "-DREGEX=--collocation: expected hermite-simpson or radau, got 'gauss'" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_radau_compressed
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--collocation;radau;--transcription;compressed;--fits;${_fits}" -DRC=2
      "-DREGEX=--transcription: compressed eliminates the Hermite" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_radau_points
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--collocation;radau;--radau-points;0;--fits;${_fits}" -DRC=2
      "-DREGEX=--radau-points: expected 1 to 12, got 0" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_radau_too_many_points
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--collocation;radau;--radau-points;12;--segments;100;--fits;${_fits}" -DRC=2
      "-DREGEX=--segments: at most 800 Radau points per burn" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_radau_points_without_radau
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--radau-points;4;--fits;${_fits}" -DRC=2
      "-DREGEX=--radau-points: applies to --collocation radau only" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_payload_map_bad_sparsity
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;payload-map;--altitudes-km;300:400:100;--sparsity;banded;--fits;${_fits}" -DRC=2
      "-DREGEX=--sparsity: expected dense or structural, got 'banded'" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  ascendo_cli_json(cli_optimize_default_json ARGS optimize --json --fits ${_fits} EXPECT
    "status==solved"
    "objective=1.75557065~2e-7"
    "injection.r_km=6649.7~1e-4"
    "injection.inertial_speed_mps=8041.57~1e-4"
    "injection.inertial_flight_angle_deg=90.94~1e-6"
    "orbit.a_km=7218.6173~1e-3"
    "resimulated.injection.r_km=6649.680141~1e-4"
    "resimulated.injection.inertial_speed_mps=8041.558448~2e-5"
    "resimulated.injection.inertial_flight_angle_deg=90.9404088~2e-6")
  add_test(NAME cli_optimize_bad_segments
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--segments;1;--fits;${_fits}" -DRC=2
      "-DREGEX=--segments: must be at least 2" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_guess_missing
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--guess;${CMAKE_CURRENT_BINARY_DIR}/no_such_guess_dir;--fits;${_fits}" -DRC=2
      "-DREGEX=no_such_guess_dir/states.csv" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_mesh_tol
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--mesh-tol;1e-20;--fits;${_fits}" -DRC=2
      "-DREGEX=--mesh-tol: below 1e-13" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # The guess generator: an unknown value, a generator beside --guess DIR, and a kick
  # for a generator that flies no gravity turn each exit 2 naming the option.
  add_test(NAME cli_optimize_bad_guess_from
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--guess-from;tangent-law;--fits;${_fits}" -DRC=2
      "-DREGEX=--guess-from: expected gravity-turn, interpolate or auto, got 'tangent-law'" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_guess_from_with_guess_dir
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--guess-from;interpolate;--guess;${CMAKE_CURRENT_BINARY_DIR};--fits;${_fits}" -DRC=2
      "-DREGEX=--guess-from: a guess read with --guess replaces the generator" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_guess_kick_without_turn
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--guess-from;interpolate;--guess-kick-deg;2;--fits;${_fits}" -DRC=2
      "-DREGEX=--guess-kick-deg: sets the gravity turn of the guess" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_guess_kick
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--guess-kick-deg;95;--fits;${_fits}" -DRC=2
      "-DREGEX=--guess-kick-deg: must lie in" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_hessian
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--hessian;bfgs;--fits;${_fits}" -DRC=2
      "-DREGEX=--hessian: expected exact or lbfgs" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_sparsity
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--sparsity;sparse;--fits;${_fits}" -DRC=2
      "-DREGEX=--sparsity: expected dense or structural" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_optimize_bad_transcription
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--transcription;radau;--fits;${_fits}" -DRC=2
      "-DREGEX=--transcription: expected separated or compressed, got 'radau'" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # Strap-on boosters to a five-element elliptic orbit from Andøya, maximum payload.
  # The argument of perigee is the rtol-1e-12 re-flight's, 119.999017 deg, within 2 x
  # the largest gap of the default rtol-1e-9 re-flight to it seen so far (2.1e-5 deg:
  # a change of the solution in its 14th digit moved the rtol-1e-9 value by that much).
  # docs/optimizer.md: 275.8 kg, re-flown 250.005 x 799.996 km, i 89.8, RAAN 15.2,
  # arg. of perigee 119.999 deg. Tolerances: the payload loop stops when the payload
  # moves by less than 0.01 kg (opt::optimize), so 0.01 kg; the re-flown
  # elements 2 x their change at rtol 1e-12, atol 1000 x smaller (perigee 7.3e-5 km,
  # apogee 5.1e-4 km), the plane angles, which the solve
  # fixes, to Ipopt's tol (1e-8 rad = 6e-7 deg) rounded up to 1e-6 deg.
  ascendo_cli_json(cli_optimize_boosters_five_elements
    ARGS optimize ${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml --json --fits ${_fits}
      --maximize payload --allow-yaw --target perigee_km=250 --target apogee_km=800
      --target inclination_deg=89.8 --target raan_deg=15.2 --target arg_perigee_deg=120
    EXPECT
    "status==solved"
    "payload_kg=275.80508~0.01"
    "resimulated.orbit.perigee_alt_km=250.005397~2e-4"
    "resimulated.orbit.apogee_alt_km=799.996363~1e-3"
    "resimulated.orbit.inclination_deg=89.800002~1e-6"
    "resimulated.orbit.raan_deg=15.200004~1e-6"
    "resimulated.orbit.arg_perigee_deg=119.999017~5e-5")
  # Stage 2 cut off early into a circular orbit the full burns overshoot (188.44 s in
  # full; docs/optimizer.md: 179.72 s, re-flown 271.46 x 271.56 km). The stage burns
  # ending at 310.17 s leave 2529.80 kg at its cut-off (structure, stage 3 and 338.5 kg
  # unburnt). Tolerances: 2 x the change at rtol 1e-12, atol 1000 x smaller (burn
  # 4.4e-7 s, J 7.6e-9, perigee 6.3e-5 km, apogee 3.6e-5 km) but no less than Ipopt's
  # tol in canonical units for the free duration (1e-8 x 806 s = 8e-6 s -> 1e-5 s, and
  # mdot x 1e-5 s = 4e-4 kg for the mass).
  ascendo_cli_json(cli_optimize_middle_stage_cutoff
    ARGS optimize --json --fits ${_fits} --target circular_km=271.56 --cutoff 2=20 EXPECT
    "status==solved"
    "stage_burn_s[0]=130.455708~1e-9"
    "stage_burn_s[1]=179.716042~1e-5"
    "stage_burn_s[2]=150.054299~1e-9"
    "burn_phases[1].mass_end_kg=2529.80394~1e-3"
    "objective=0.62246588~2e-8"
    "resimulated.orbit.perigee_alt_km=271.464454~2e-4"
    "resimulated.orbit.apogee_alt_km=271.562500~1e-4")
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
      "-DREGEX=--azimuth: expected a finite decimal number" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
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
include(${CMAKE_CURRENT_LIST_DIR}/docs.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/mission_model.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/verify.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/calibrate.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/hostile_input.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/orbit_json.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/exponential_atmosphere.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/cli_experience.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/mahia_case.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/payload_map.cmake)

# `ascendo disperse`: byte-identical outputs for --threads 1 and 2, the documented
# columns, --json, bad input with status 2 and no output (tests/apps/disperse_check.py).
if(TARGET ascendo_cli)
  add_test(NAME cli_disperse
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/disperse_check.py $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR}/data/dispersions/paper_guajira.toml ${PROJECT_BINARY_DIR}/cli-test-out/disperse)
  # Under MPI (a build with -DASCENDO_WITH_MPI=ON): two processes against one, byte for byte.
  if(TARGET ascendo_mpi)
    add_test(NAME cli_disperse_mpi
      COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/disperse_mpi_check.py ${MPIEXEC_EXECUTABLE}
        $<TARGET_FILE:ascendo_cli> ${PROJECT_SOURCE_DIR}/data/dispersions/paper_guajira.toml
        ${PROJECT_BINARY_DIR}/cli-test-out/disperse-mpi)
    set_tests_properties(cli_disperse_mpi PROPERTIES LABELS mpi TIMEOUT 600 ENVIRONMENT
      "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl=self,vader;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
  endif()
endif()

# `simulate --pitch-table`: the optimiser's pitch_program.csv re-flown from the command
# line (within 2 km of the optimiser's re-flight), and a bad table refused by file,
# column and row with exit status 2 and no output files.
if(TARGET ascendo_cli)
  add_test(NAME cli_simulate_pitch_table_of_optimize
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:ascendo_cli> -DFITS=${PROJECT_SOURCE_DIR}/data/fits
      -DOUT=${PROJECT_BINARY_DIR}/cli-pitch-table -DPYTHON=${ASCENDO_PYTHON}
      -P ${CMAKE_CURRENT_LIST_DIR}/pitch_table.cmake)
  set_tests_properties(cli_simulate_pitch_table_of_optimize PROPERTIES LABELS slow)
  file(WRITE ${PROJECT_BINARY_DIR}/cli-pitch-table-bad.csv "t_s,pitch_deg,yaw_deg\n20,5,45\n10,6,45\n")
  add_test(NAME cli_simulate_pitch_table_bad
    COMMAND ${CMAKE_COMMAND}
      "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;--pitch-table;${PROJECT_BINARY_DIR}/cli-pitch-table-bad.csv;--csv;${PROJECT_BINARY_DIR}/cli-pitch-table-bad-out"
      -DRC=2 "-DREGEX=cli-pitch-table-bad.csv: row 2, column t_s: times must increase strictly"
      -DABSENT=${PROJECT_BINARY_DIR}/cli-pitch-table-bad-out
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()

# `optimize` path maxima on the CVODE re-flight against the re-flown CSV files, and the
# warnings beyond the usual values (tests/apps/path_limits_check.py).
if(TARGET ascendo_cli)
  add_test(NAME cli_optimize_path_maxima_and_warnings
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/path_limits_check.py $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR}/data/fits ${PROJECT_BINARY_DIR}/cli-path-limits)
  set_tests_properties(cli_optimize_path_maxima_and_warnings PROPERTIES LABELS slow)
endif()

# The example liquid launcher from Kourou (data/cases/liquid_kourou.toml): the
# maximum-payload ascent to 400 km with --max-aoa-deg 5 --max-q-kpa 45 verifies, its
# re-flight lies within 1 km of the orbit and within the limits (measured from the
# re-flown CSV), and `simulate --pitch-table` of its program is within 2 km
# (tests/apps/liquid_kourou_check.py).
if(TARGET ascendo_cli)
  add_test(NAME cli_liquid_kourou_optimize
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/liquid_kourou_check.py $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou.toml ${PROJECT_BINARY_DIR}/cli-test-out/liquid-kourou)
  set_tests_properties(cli_liquid_kourou_optimize PROPERTIES LABELS slow)
endif()

# `optimize --export-guess` (ascendo-ascent-problem/2, what bench/peers/casadi_ascent.py
# solves) against the case files: the boosters case's five burn phases, pad start,
# five elements and maximum-payload objective; the paper's burns after the kick and
# its injection target; a refused request leaves no file (tests/apps/export_problem_check.py).
if(TARGET ascendo_cli)
  add_test(NAME cli_export_problem_matches_case
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/export_problem_check.py $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/cli-test-out/export-problem)
endif()

# The throttle as an optimisation control on the Kourou example: with stage 1 throttleable
# in [0.6, 1] under a 35 kPa limit the payload is at least the fixed bucket's under 45 kPa, the re-flown
# q and throttle (from the mass flow of resimulated_vehicle.csv) stay within their limits,
# `simulate --pitch-table` flies the written throttle, and bad bounds exit 2
# (tests/apps/throttle_bucket_check.py).
if(TARGET ascendo_cli)
  add_test(NAME cli_throttle_bucket_optimize
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/throttle_bucket_check.py $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou.toml ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml
      ${PROJECT_BINARY_DIR}/cli-test-out/throttle-bucket)
  set_tests_properties(cli_throttle_bucket_optimize PROPERTIES LABELS slow)
endif()

# The two-burn ascent of the Kourou example's restartable upper stage
# (data/cases/liquid_kourou_restart.toml) to a 700 km circular orbit, re-flown by
# CVODE, against the direct ascent of data/cases/liquid_kourou.toml
# (tests/apps/liquid_kourou_restart_check.py).
if(TARGET ascendo_cli)
  add_test(NAME cli_liquid_kourou_restart_optimize
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/liquid_kourou_restart_check.py $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou_restart.toml ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou.toml
      ${PROJECT_SOURCE_DIR}/data/fits ${PROJECT_BINARY_DIR}/cli-test-out/liquid-kourou-restart)
  set_tests_properties(cli_liquid_kourou_restart_optimize PROPERTIES LABELS slow)
endif()

# --guess DIR on a case whose fairing drops at an altitude: the files --csv wrote number
# the program's burn phases (the stage-2 burn cut at the drop), and the solve started
# from them verifies.
if(TARGET ascendo_cli)
  set(_fairing_guess ${PROJECT_BINARY_DIR}/cli-test-out/fairing-altitude-guess)
  set(_fairing_args --fits ${PROJECT_SOURCE_DIR}/data/fits --target circular_km=400 --maximize payload
    --max-aoa-deg 5 --max-q-kpa 45)
  add_test(NAME cli_fairing_altitude_writes_guess
    COMMAND ascendo_cli optimize ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou_fairing_altitude.toml ${_fairing_args}
      --csv ${_fairing_guess})
  add_test(NAME cli_fairing_altitude_from_guess
    COMMAND ascendo_cli optimize ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou_fairing_altitude.toml ${_fairing_args}
      --guess ${_fairing_guess})
  set_tests_properties(cli_fairing_altitude_writes_guess PROPERTIES FIXTURES_SETUP fairing_guess
    PASS_REGULAR_EXPRESSION "status: solved")
  set_tests_properties(cli_fairing_altitude_writes_guess cli_fairing_altitude_from_guess PROPERTIES
    FAIL_REGULAR_EXPRESSION "error:")
  set_tests_properties(cli_fairing_altitude_from_guess PROPERTIES FIXTURES_REQUIRED fairing_guess
    PASS_REGULAR_EXPRESSION "status: solved.*guess: file.*jettison fairing at its trigger: t = 148\\.[0-9]+ s")
  # Its pitch_program.csv numbers the vehicle's burn phases (the two pieces around the
  # drop joined): simulate --pitch-table flies it to the 400 km orbit within 2 km.
  add_test(NAME cli_fairing_altitude_pitch_table
    COMMAND ascendo_cli simulate ${PROJECT_SOURCE_DIR}/data/cases/liquid_kourou_fairing_altitude.toml
      --pitch-table ${_fairing_guess}/pitch_program.csv)
  set_tests_properties(cli_fairing_altitude_pitch_table PROPERTIES FIXTURES_REQUIRED fairing_guess
    FAIL_REGULAR_EXPRESSION "error:"
    PASS_REGULAR_EXPRESSION "perigee (39[89]|40[01])\\.[0-9] km, apogee (39[89]|40[01])\\.[0-9] km")
endif()
