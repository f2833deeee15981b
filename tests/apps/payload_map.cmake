# `ascendo payload-map`: the JSON schema and the CSV read back (payload_map_check.py), and
# bad grids refused with exit status 2, a message naming the option and no output directory.
if(TARGET ascendo_cli)
  find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
  set(_out ${PROJECT_BINARY_DIR}/cli-test-out)
  add_test(NAME cli_payload_map_json
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/payload_map_check.py $<TARGET_FILE:ascendo_cli>
      ${_out}/payload_map_json --altitudes-km 300:400:100 --steer-from liftoff)
  add_test(NAME cli_payload_map_no_secant
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/payload_map_check.py $<TARGET_FILE:ascendo_cli>
      ${_out}/payload_map_no_secant --altitudes-km 300:400:50 --steer-from liftoff --no-secant)
  function(ascendo_payload_map_refusal name regex)
    add_test(NAME cli_payload_map_refuses_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;payload-map;${ARGN};--csv;${_out}/payload_map_${name}"
        -DRC=2 "-DREGEX=${regex}" -DABSENT=${_out}/payload_map_${name}
        -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  endfunction()
  ascendo_payload_map_refusal(decreasing "command line: --altitudes-km: the first altitude A exceeds the last B"
    --altitudes-km 500:300:100)
  ascendo_payload_map_refusal(zero_step "command line: --altitudes-km: STEP must be positive" --altitudes-km 300:500:0)
  ascendo_payload_map_refusal(negative_step "command line: --altitudes-km: STEP must be positive" --altitudes-km 300:500:-50)
  ascendo_payload_map_refusal(nan "command line: --altitudes-km: " --altitudes-km 300:nan:100)
  ascendo_payload_map_refusal(malformed "command line: --altitudes-km: expected A:B:STEP" --altitudes-km 300:500)
  ascendo_payload_map_refusal(too_many "command line: --altitudes-km: more than 2000 altitudes" --altitudes-km 200:1000:0.1)
  ascendo_payload_map_refusal(too_many_points "command line: --altitudes-km and --inclinations-deg: 2002 points"
    --altitudes-km 200:1200:1 --inclinations-deg 40,41)
  ascendo_payload_map_refusal(empty_list "command line: --inclinations-deg" --altitudes-km 300:400:100 --inclinations-deg ,)
  ascendo_payload_map_refusal(low_orbit "command line: --altitudes-km: must lie between 80.0 km" --altitudes-km 50:300:50)
endif()
