# The two-stage liquid launcher from Mahia (data/cases/mahia_two_stage.toml, written
# from docs/case-file.md): `ascendo simulate` reaches orbit with a perigee above
# 150 km, the altitude below which a low orbit decays within days; its orbit agrees
# with its injection state by two-body relations computed in Python.
if(TARGET ascendo_cli)
  set(_mahia ${PROJECT_SOURCE_DIR}/data/cases/mahia_two_stage.toml)
  ascendo_cli_json(cli_simulate_mahia_reaches_orbit ARGS simulate ${_mahia} --json EXPECT
    "reached_orbit==true"
    "orbit.perigee_alt_km>150"
    "orbit.apogee_alt_km<2000")
  add_test(NAME cli_simulate_mahia_orbit_matches_injection
    COMMAND ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_orbit_json.py $<TARGET_FILE:ascendo_cli> ${_mahia})
endif()
