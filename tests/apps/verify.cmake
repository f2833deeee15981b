# `ascendo optimize` reports "solved" only when the CVODE re-flight lands on the
# target (opt/verify.hpp); a re-flight that misses it is status reflight_mismatch,
# exit 4, with the failing checks in the JSON. The differences pinned here are the
# re-flown minus the target values measured at HEAD (docs/optimizer.md).
if(TARGET ascendo_cli)
  set(_cli $<TARGET_FILE:ascendo_cli>)
  set(_fits ${PROJECT_SOURCE_DIR}/data/fits)
  set(_vj ${CMAKE_CURRENT_LIST_DIR}/verify_json.cmake)
  set(_vout ${PROJECT_BINARY_DIR}/cli-test-out/verify)
  # The default case at 20 segments: within 0.1 km and 0.1 m/s (measured 20 m, 12 mm/s).
  add_test(NAME cli_verify_default_passes
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--json;--fits;${_fits}" -DRC=0 -DSTATUS=solved
      "-DCHECKS=r_km:passed:-0.1:0.1;inertial_speed_mps:passed:-0.1:0.1;inertial_flight_angle_deg:passed:-0.005:0.005"
      -P ${_vj})
  # 2 segments per burn: re-flown r -3.35 km, V -40.5 m/s.
  add_test(NAME cli_verify_two_segments_mismatch
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--json;--segments;2;--fits;${_fits}" -DRC=4
      -DSTATUS=reflight_mismatch "-DCHECKS=r_km:failed:-3.5:-3.2;inertial_speed_mps:failed:-41:-40"
      "-DREGEX=verification failed: .*r_km: re-flown 6646.35, target 6649.7" -P ${_vj})
  # The same with the tolerances widened past the misses: accepted.
  add_test(NAME cli_verify_two_segments_wide_tolerances
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--json;--segments;2;--fits;${_fits};--reflight-tol;r_km=4;--reflight-tol;v_mps=41;--reflight-tol;gamma_deg=0.05"
      -DRC=0 -DSTATUS=solved "-DCHECKS=r_km:passed;inertial_speed_mps:passed" -P ${_vj})
  # A circular target on 2 segments: re-flown perigee 165.6 km against 300.
  add_test(NAME cli_verify_circular_two_segments_mismatch
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--json;--segments;2;--target;circular_km=300;--fits;${_fits}"
      -DRC=4 -DSTATUS=reflight_mismatch "-DCHECKS=perigee_alt_km:failed:-135:-133;apogee_alt_km:passed" -P ${_vj})
  add_test(NAME cli_verify_circular_passes
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--json;--target;circular_km=300;--fits;${_fits}"
      -DRC=0 -DSTATUS=solved "-DCHECKS=perigee_alt_km:passed:-0.5:0.5;apogee_alt_km:passed:-1:1" -P ${_vj})
  # The boosters case with a 7 kg stage-2 structure: re-flown V +13.7 m/s.
  file(MAKE_DIRECTORY ${_vout}/cases)
  file(READ ${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml _boosters)
  string(REPLACE "structure_kg = 812.60" "structure_kg = 7.0" _boosters "${_boosters}")
  string(REPLACE "\"../aero/cd_paper.csv\"" "\"${PROJECT_SOURCE_DIR}/data/aero/cd_paper.csv\"" _boosters "${_boosters}")
  file(WRITE ${_vout}/cases/boosters_light_stage2.toml "${_boosters}")
  add_test(NAME cli_verify_boosters_light_stage2_mismatch
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;${_vout}/cases/boosters_light_stage2.toml;--json;--fits;${_fits}"
      -DRC=4 -DSTATUS=reflight_mismatch "-DCHECKS=inertial_speed_mps:failed:13:14.5;r_km:failed" -P ${_vj})
  # Five elements from Andøya: every requested element is checked.
  add_test(NAME cli_verify_boosters_five_elements
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml;--json;--fits;${_fits};--maximize;payload;--allow-yaw;--target;perigee_km=250;--target;apogee_km=800;--target;inclination_deg=89.8;--target;raan_deg=15.2;--target;arg_perigee_deg=120"
      -DRC=0 -DSTATUS=solved
      "-DCHECKS=perigee_alt_km:passed:-0.1:0.1;apogee_alt_km:passed:-0.1:0.1;inclination_deg:passed:-0.001:0.001;raan_deg:passed:-0.001:0.001;arg_perigee_deg:passed:-0.01:0.01"
      -P ${_vj})
  add_test(NAME cli_verify_bad_tolerance_key
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--reflight-tol;r_m=1;--fits;${_fits}" -DRC=2
      "-DREGEX=--reflight-tol r_m: unknown tolerance" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_verify_bad_tolerance_value
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--reflight-tol;v_mps=-1;--fits;${_fits}" -DRC=2
      "-DREGEX=--reflight-tol v_mps: a tolerance must be finite and positive" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # The text output names the failing numbers too.
  add_test(NAME cli_verify_two_segments_text
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};optimize;--segments;2;--fits;${_fits}" -DRC=4
      "-DREGEX=status: reflight_mismatch.*verification .CVODE re-flight against the target.: FAILED.*r_km +6649.700000 +6646.354896 +-3.345104 +1  MISMATCH"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # The exit statuses are listed in the help.
  add_test(NAME cli_help_lists_exit_statuses
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cli};--help" -DRC=0
      "-DREGEX=Exit status:.*2  bad input.*3  solver failure.*4  verification failure" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()

# Targets the vehicle cannot reach are refused before any work, naming the keys.
if(TARGET ascendo_cli)
  add_test(NAME cli_verify_target_perigee_inside_the_earth
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--target;apogee_km=300;--target;e=0.05;--fits;${PROJECT_SOURCE_DIR}/data/fits"
      -DRC=2 "-DREGEX=--target apogee_km and e: the perigee they imply .* lies at -336.0 km altitude"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_verify_target_escape
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--target;e=1.5;--fits;${PROJECT_SOURCE_DIR}/data/fits"
      -DRC=2 "-DREGEX=--target e: e >= 1 is an escape" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_verify_target_inclination_below_latitude
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--target;circular_km=300;--target;inclination_deg=5;--fits;${PROJECT_SOURCE_DIR}/data/fits"
      -DRC=2 "-DREGEX=--target inclination_deg: 5 deg is not reachable by a direct ascent from latitude 12.06 deg"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()

# The Cd fit is chosen by content: another table under the paper's file name is
# refused (exit 2, naming the case file and vehicle.cd_table, and the command that
# fits it); a zero-Cd table there flies without drag (no fit) and verifies.
if(TARGET ascendo_cli)
  set(_vout ${PROJECT_BINARY_DIR}/cli-test-out/verify)
  file(READ ${PROJECT_SOURCE_DIR}/data/aero/cd_paper.csv _cd)
  file(READ ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml _paper)
  foreach(_kind heavy zero)
    if(_kind STREQUAL "heavy")
      string(REGEX REPLACE ",0\\." ",1." _table "${_cd}")  # Cd + 1 at every node below 1
    else()
      string(REGEX REPLACE ",[0-9.]+\n" ",0\n" _table "${_cd}")
    endif()
    file(WRITE ${_vout}/${_kind}/aero/cd_paper.csv "${_table}")
    file(WRITE ${_vout}/${_kind}/cases/paper.toml "${_paper}")
  endforeach()
  add_test(NAME cli_verify_fit_by_content_refuses_another_table
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;${_vout}/heavy/cases/paper.toml;--fits;${PROJECT_SOURCE_DIR}/data/fits"
      -DRC=2 "-DREGEX=heavy/cases/paper.toml: vehicle.cd_table: no fit in .* was made from the Cd table .*cd_paper.json was fitted to data/aero/cd_paper.csv .*run `ascendo fit --cd "
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  add_test(NAME cli_verify_zero_cd_flies_without_drag
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;${_vout}/zero/cases/paper.toml;--json;--fits;${PROJECT_SOURCE_DIR}/data/fits"
      -DRC=0 -DSTATUS=solved "-DCHECKS=r_km:passed:-0.1:0.1;inertial_speed_mps:passed:-0.1:0.1" -P ${_vj})
  add_test(NAME cli_verify_zero_cd_model_named
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;${_vout}/zero/cases/paper.toml;--fits;${PROJECT_SOURCE_DIR}/data/fits"
      -DRC=0 "-DREGEX=models: .*atmosphere_ardc1959.json, constant Cd 0.000000" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()
