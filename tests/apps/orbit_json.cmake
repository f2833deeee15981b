# `ascendo simulate --json`: the reported orbit agrees with the reported injection state
# by two-body relations computed independently in Python (tests/apps/check_orbit_json.py).
if(TARGET ascendo_cli)
  find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
  add_test(NAME cli_simulate_orbit_matches_injection
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_orbit_json.py $<TARGET_FILE:ascendo_cli>)
  add_test(NAME cli_simulate_boosters_orbit_matches_injection
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_orbit_json.py $<TARGET_FILE:ascendo_cli>
      ${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml)
endif()
