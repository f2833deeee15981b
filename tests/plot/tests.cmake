# Figures and overflight report (tools/plot/ascendo_plot.py), run by pytest against the
# ascendo executable built here. Needs the packages of tools/plot/requirements.txt
# (scripts/install-python-deps.sh installs them into the python3 found below).
find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
add_test(NAME plot_figures
  COMMAND ${ASCENDO_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR}/test_plot.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_figures PROPERTIES
  ENVIRONMENT "ASCENDO=$<TARGET_FILE:ascendo_cli>;MPLBACKEND=Agg"
  LABELS plot TIMEOUT 600)
# The installed bin/ascendo-plot (apps/CMakeLists.txt), run from a directory outside the
# source tree: it finds the installed ascendo beside itself and writes the figures.
if(TEST install_tree)
  set(_plot_run ${PROJECT_BINARY_DIR}/plot-installed)
  file(MAKE_DIRECTORY ${_plot_run})
  add_test(NAME plot_installed
    COMMAND ${PROJECT_BINARY_DIR}/install-test/bin/ascendo-plot --out ${_plot_run}/figures --no-optimize
      --azimuths 0,45 --speed-azimuths 45 --overflight-step 45 --formats png
    WORKING_DIRECTORY ${_plot_run})
  set_tests_properties(plot_installed PROPERTIES FIXTURES_REQUIRED ascendo_installed
    ENVIRONMENT "MPLBACKEND=Agg" LABELS plot TIMEOUT 600
    PASS_REGULAR_EXPRESSION "ascendo_plot: wrote [0-9]+ files into .*figures/ \\(data from [^)]*install-test/bin/ascendo\\)")
endif()
# Dispersion figures (ascendo_plot.py --dispersion DIR) on a synthetic 2-D normal run
# written by the test; no ascendo run needed.
add_test(NAME plot_dispersion
  COMMAND ${ASCENDO_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR}/test_dispersion_plot.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_dispersion PROPERTIES ENVIRONMENT "MPLBACKEND=Agg" LABELS plot TIMEOUT 300)
# The payload-map figure (ascendo_plot.py --payload-map DIR) on a payload_map.csv written by the test.
add_test(NAME plot_payload_map
  COMMAND ${ASCENDO_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR}/test_payload_map_plot.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_payload_map PROPERTIES ENVIRONMENT "MPLBACKEND=Agg" LABELS plot TIMEOUT 300)
