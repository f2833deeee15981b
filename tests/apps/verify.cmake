# Wrong answers must not be reported as right.
#  - `ascendo optimize` says "solved" only when the CVODE re-flight lands on the
#    target (opt/verify.hpp); a re-flight that misses it is status
#    reflight_mismatch, exit 4, with the failing checks in the JSON. The pinned
#    differences are re-flown minus target, measured (docs/optimizer.md).
#  - Unreachable orbit targets, another Cd table under the fit's file name, a
#    calibration that does not converge and a rocket that cannot lift off are
#    refused with the reason.
if(TARGET ascendo_cli)
  set(_cli $<TARGET_FILE:ascendo_cli>)
  set(_fits ${PROJECT_SOURCE_DIR}/data/fits)
  set(_vdir ${CMAKE_CURRENT_LIST_DIR})
  set(_vout ${PROJECT_BINARY_DIR}/cli-test-out/verify)

  # NAME RC STATUS CHECKS ARGS...: optimize --json, status and checks (verify_json.cmake).
  function(ascendo_verify_json name rc status checks)
    add_test(NAME cli_verify_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--json;--fits;${_fits};${ARGN}" -DRC=${rc}
        -DSTATUS=${status} "-DCHECKS=${checks}" -P ${_vdir}/verify_json.cmake)
  endfunction()
  # NAME RC REGEX ARGS...: any command, exit status and output (cli_expect.cmake).
  function(ascendo_verify_expect name rc regex)
    add_test(NAME cli_verify_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};${ARGN}" -DRC=${rc} "-DREGEX=${regex}" -P ${_vdir}/cli_expect.cmake)
  endfunction()

  # The default case at 20 segments: within 0.1 km and 0.1 m/s (measured 20 m, 12 mm/s).
  ascendo_verify_json(default_passes 0 solved
    "r_km:passed:-0.1:0.1;inertial_speed_mps:passed:-0.1:0.1;inertial_flight_angle_deg:passed:-0.005:0.005")
  # 2 segments per burn: re-flown r -3.35 km, V -40.5 m/s.
  ascendo_verify_json(two_segments_mismatch 4 reflight_mismatch
    "r_km:failed:-3.5:-3.2;inertial_speed_mps:failed:-41:-40" --segments 2)
  ascendo_verify_expect(two_segments_message 4 "verification failed: .*r_km: re-flown 6646.35, target 6649.7"
    optimize --json --segments 2 --fits ${_fits})
  # The text output names the failing numbers too.
  # The re-flown radius is pinned to 10 m: the re-flight is an rtol-1e-9 integration
  # whose last printed digits follow the integrator's step sequence.
  ascendo_verify_expect(two_segments_text 4
    "status: reflight_mismatch.*verification .CVODE re-flight against the target.: FAILED.*r_km +6649.700000 +6646.35[0-9]+ +-3.34[0-9]+ +1  MISMATCH"
    optimize --segments 2 --fits ${_fits})
  # The same with the tolerances widened past the misses: accepted.
  ascendo_verify_json(two_segments_wide_tolerances 0 solved "r_km:passed;inertial_speed_mps:passed"
    --segments 2 --reflight-tol r_km=4 --reflight-tol v_mps=41 --reflight-tol gamma_deg=0.05)
  # A circular target on 2 segments: re-flown perigee 165.6 km against 300.
  ascendo_verify_json(circular_two_segments_mismatch 4 reflight_mismatch
    "perigee_alt_km:failed:-135:-133;apogee_alt_km:passed" --segments 2 --target circular_km=300)
  ascendo_verify_json(circular_passes 0 solved "perigee_alt_km:passed:-0.5:0.5;apogee_alt_km:passed:-1:1"
    --target circular_km=300)
  # The boosters case with a 7 kg stage-2 structure: re-flown V +13.7 m/s.
  file(READ ${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml _boosters)
  string(REPLACE "structure_kg = 812.60" "structure_kg = 7.0" _boosters "${_boosters}")
  string(REPLACE "\"../aero/cd_paper.csv\"" "\"${PROJECT_SOURCE_DIR}/data/aero/cd_paper.csv\"" _boosters "${_boosters}")
  # The paper's Table 3 injection state as this vehicle's target (the boosters case
  # states none; the optimiser has no default target).
  string(APPEND _boosters "\n[target]\nradius_km = 6649.7\ninertial_speed_mps = 8041.57\ninertial_flight_angle_deg = 90.94\n")
  file(WRITE ${_vout}/cases/boosters_light_stage2.toml "${_boosters}")
  # From the gravity turn (--guess-from gravity-turn): auto interpolates here (the turn ends far from the
  # target) and lands on a solution whose re-flight meets the target.
  ascendo_verify_json(boosters_light_stage2_mismatch 4 reflight_mismatch "inertial_speed_mps:failed:13:14.5;r_km:failed"
    ${_vout}/cases/boosters_light_stage2.toml --guess-from gravity-turn)
  # Five elements from Andøya: every requested element is checked.
  ascendo_verify_json(boosters_five_elements 0 solved
    "perigee_alt_km:passed:-0.1:0.1;apogee_alt_km:passed:-0.1:0.1;inclination_deg:passed:-0.001:0.001;raan_deg:passed:-0.001:0.001;arg_perigee_deg:passed:-0.01:0.01"
    ${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml --maximize payload --allow-yaw --target perigee_km=250
    --target apogee_km=800 --target inclination_deg=89.8 --target raan_deg=15.2 --target arg_perigee_deg=120)
  ascendo_verify_expect(bad_tolerance_key 2 "--reflight-tol r_m: unknown tolerance" optimize --reflight-tol r_m=1)
  ascendo_verify_expect(bad_tolerance_value 2 "--reflight-tol v_mps: a tolerance must be finite and positive"
    optimize --reflight-tol v_mps=-1)
  ascendo_verify_expect(help_lists_exit_statuses 0
    "Exit status:.*2  bad input.*3  solver failure.*4  verification failure" --help)

  # Targets the vehicle cannot reach are refused before any work, naming the keys.
  ascendo_verify_expect(target_perigee_inside_the_earth 2
    "--target apogee_km and e: the perigee they imply .* lies at -336.0 km altitude"
    optimize --target apogee_km=300 --target e=0.05 --fits ${_fits})
  ascendo_verify_expect(target_escape 2 "--target e: e >= 1 is an escape" optimize --target e=1.5 --fits ${_fits})
  ascendo_verify_expect(target_inclination_below_latitude 2
    "--target inclination_deg: 5 deg is not reachable by a direct ascent from latitude 12.06 deg"
    optimize --target circular_km=300 --target inclination_deg=5 --fits ${_fits})

  # The Cd fit is chosen by content: another table under the paper's file name does
  # not get the paper's fit; its own is made (a one-line note naming the case's key)
  # and cached, here in a scratch cache; a zero-Cd table there flies without drag (no
  # fit) and verifies.
  file(READ ${PROJECT_SOURCE_DIR}/data/aero/cd_paper.csv _cd)
  file(READ ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml _paper)
  string(REGEX REPLACE ",0\\." ",1." _heavy "${_cd}")  # Cd + 1 at every node below 1
  string(REGEX REPLACE ",[0-9.]+\n" ",0\n" _zero "${_cd}")
  foreach(_kind heavy zero)
    file(WRITE ${_vout}/${_kind}/aero/cd_paper.csv "${_${_kind}}")
    file(WRITE ${_vout}/${_kind}/cases/paper.toml "${_paper}")
  endforeach()
  add_test(NAME cli_verify_fit_cache_cleared COMMAND ${CMAKE_COMMAND} -E rm -rf ${_vout}/heavy/cache)
  set_tests_properties(cli_verify_fit_cache_cleared PROPERTIES FIXTURES_SETUP verify_heavy_cache)
  add_test(NAME cli_verify_fit_by_content_fits_another_table
    COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${_vout}/heavy/cache
      ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;${_vout}/heavy/cases/paper.toml;--fits;${_fits};--export-guess;${_vout}/heavy/problem.json"
      -DRC=0 "-DREGEX=ascendo: note: fitted the Cd table [^\n]*heavy/[^\n]*aero/cd_paper.csv \\(fnv1a64:[0-9a-f]+, vehicle.cd_table\\)[^\n]*; cached in ${_vout}/heavy/cache/ascendo/fits/cd_mach-"
      -P ${_vdir}/cli_expect.cmake)
  set_tests_properties(cli_verify_fit_by_content_fits_another_table PROPERTIES FIXTURES_REQUIRED verify_heavy_cache)
  ascendo_verify_json(zero_cd_flies_without_drag 0 solved "r_km:passed:-0.1:0.1;inertial_speed_mps:passed:-0.1:0.1"
    ${_vout}/zero/cases/paper.toml)
  ascendo_verify_expect(zero_cd_model_named 0 "models: .*atmosphere_ardc1959.json, constant Cd 0.000000"
    optimize ${_vout}/zero/cases/paper.toml --fits ${_fits})

  # `ascendo calibrate` to a radius the vehicle only passes on its way down: exit 3
  # with the reason, in the text and in the JSON.
  ascendo_verify_expect(calibrate_not_converged 3
    "calibration FAILED: the calibrated flight does not reach orbit.*solve failed: calibrate: "
    calibrate --radius-km 6378.2)
  ascendo_verify_expect(calibrate_not_converged_json 3
    "\"converged\": false,.*\"failure\": \"the calibrated flight does not reach orbit" calibrate --radius-km 6378.2 --json)
  # `ascendo size` with a first stage that cannot lift off: exit 2 naming --tw.
  ascendo_verify_expect(size_refuses_no_liftoff 2
    "--tw: stage 1 thrust_to_weight: the lift-off thrust-to-weight ratio must exceed 1, got 0.5"
    size --tw 0.5,0.9,1.1 --toml)
endif()

# A target that leaves the perigee free (a alone) is met by a re-flight that falls
# back: every orbit re-flight must also keep its perigee above the 80 km floor the
# targets are validated against (measured: a = 6799.96 km, perigee -728 km).
if(TARGET ascendo_cli)
  add_test(NAME cli_verify_perigee_floor
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--json;--fits;${PROJECT_SOURCE_DIR}/data/fits;--target;a_km=6800"
      -DRC=4 -DSTATUS=reflight_mismatch "-DCHECKS=perigee_floor_alt_km:failed:-900:-700;a_km:passed"
      -P ${CMAKE_CURRENT_LIST_DIR}/verify_json.cmake)
  # No files from an answer that failed verification.
  add_test(NAME cli_verify_no_csv_on_mismatch
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--segments;2;--fits;${PROJECT_SOURCE_DIR}/data/fits;--csv;${PROJECT_BINARY_DIR}/cli-test-out/verify-no-csv"
      -DRC=4 "-DREGEX=reflight_mismatch" -DABSENT=${PROJECT_BINARY_DIR}/cli-test-out/verify-no-csv
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()
