# Golden outputs recorded before the mission-model redesign (tests/golden/manifest.json):
# `simulate --json` of both example cases to 1e-12 relative, `optimize --json` of three
# problems to 1e-9 in objective, injection state and orbit.
if(TARGET ascendo_cli)
  find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
  add_test(NAME golden_outputs
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_golden.py $<TARGET_FILE:ascendo_cli>)
  set_tests_properties(golden_outputs PROPERTIES TIMEOUT 300 LABELS golden)
endif()
