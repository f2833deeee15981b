# `ascendo calibrate` on any vehicle: the kick bracket found by the command, targets
# of three kinds, and each answer re-flown by `ascendo simulate` with the kick written
# into the case (tests/apps/check_calibrate.py). Tolerance 1 m: what the calibration
# itself requires of its flight; the re-flight also follows the spent stages and
# samples the trajectory, which does not change the vehicle's path.
if(TARGET ascendo_cli)
  set(_cli $<TARGET_FILE:ascendo_cli>)
  set(_two ${PROJECT_SOURCE_DIR}/tests/data/two_stage_calibrate.toml)
  function(ascendo_calibrate_check name)
    add_test(NAME cli_calibrate_${name}
      COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/check_calibrate.py ${_cli} ${ARGN})
    set_tests_properties(cli_calibrate_${name} PROPERTIES PASS_REGULAR_EXPRESSION "calibrate check ok")
  endfunction()
  # The two-stage vehicle from Mahia to r = 6700 km: a kick outside the old fixed
  # bracket [0.05, 5] deg (where the command used to give up with exit 3).
  ascendo_calibrate_check(two_stage_radius ${_two} --radius-km 6700 --outside-lo 0.05 --outside-hi 5)
  ascendo_calibrate_check(two_stage_altitude ${_two} --altitude-km 300)
  ascendo_calibrate_check(two_stage_perigee ${_two} --perigee-km 6550)
  ascendo_calibrate_check(two_stage_perigee_depressed ${_two} --perigee-km 6550 --branch depressed)
  # --vehicle: the two-stage vehicle's stages over the paper's case (La Guajira, the
  # paper's Cd table and pitch program); the re-flight uses simulate --vehicle.
  ascendo_calibrate_check(vehicle_file ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml --radius-km 6700
    --vehicle ${PROJECT_SOURCE_DIR}/tests/data/two_stage_vehicle.toml)
  # The paper's case through its altitude: Table 3's 6649.7 km is 271.56 km above Re.
  ascendo_calibrate_check(paper_altitude ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml --altitude-km 271.56)

  # Bad target combinations and values: exit 2, naming the option.
  function(ascendo_calibrate_bad name regex)
    add_test(NAME cli_calibrate_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};calibrate;${ARGN}" -DRC=2 "-DREGEX=${regex}"
        -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cli_expect.cmake)
  endfunction()
  ascendo_calibrate_bad(two_targets "--radius-km/--altitude-km/--perigee-km: give only one target"
    --radius-km 6700 --perigee-km 6600)
  ascendo_calibrate_bad(three_targets "give only one target" --radius-km 6700 --altitude-km 300 --perigee-km 6600)
  ascendo_calibrate_bad(no_target_no_case_target "give one target: the case has no .target. radius" ${_two})
  ascendo_calibrate_bad(perigee_below_surface "--perigee-km: must exceed the Earth radius" --perigee-km 6000)
  ascendo_calibrate_bad(altitude_negative "--altitude-km: must be above 0" --altitude-km -5)
  ascendo_calibrate_bad(bad_branch "--branch: expected lofted or depressed, got 'steep'" --radius-km 6700 --branch steep)
  ascendo_calibrate_bad(missing_vehicle "no_such_vehicle.toml" --vehicle no_such_vehicle.toml)
endif()
