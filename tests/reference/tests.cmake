# ascendo simulate against an independent reference simulation (tests/reference/
# ascent_reference.py: Python, SciPy's DOP853, written from docs/model*.md), on the
# paper case, the boosters case and a case with lift. Needs the packages of
# tools/plot/requirements.txt (scripts/install-python-deps.sh installs them).
find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
add_test(NAME reference_simulation
  COMMAND ${ASCENDO_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR}/test_reference.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(reference_simulation PROPERTIES
  ENVIRONMENT "ASCENDO=$<TARGET_FILE:ascendo_cli>;ASCENDO_REFERENCE_WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/reference_simulation"
  LABELS reference TIMEOUT 300)
