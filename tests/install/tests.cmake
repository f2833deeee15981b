# Installs the built tree into a scratch prefix, then configures, builds and runs a
# tiny consumer project against it with find_package(ascendo).
set(ASCENDO_TEST_PREFIX ${PROJECT_BINARY_DIR}/install-test)
add_test(NAME install_tree
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${ASCENDO_TEST_PREFIX})
set_tests_properties(install_tree PROPERTIES FIXTURES_SETUP ascendo_installed)
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE=${CMAKE_CURRENT_LIST_DIR}/consumer
    -DBUILD=${PROJECT_BINARY_DIR}/install-consumer
    -DPREFIX=${ASCENDO_TEST_PREFIX}
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCOMPILER=${CMAKE_CXX_COMPILER}
    "-DSANITIZE=${ASCENDO_SANITIZE}"
    -P ${CMAKE_CURRENT_LIST_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES FIXTURES_REQUIRED ascendo_installed
  PASS_REGULAR_EXPRESSION "consumer ok")

# The installed command-line tool from an empty directory outside the trees, with no
# data or fits prepared: the embedded case and a two-stage vehicle of its own
# (run_installed_cli.cmake).
if(TARGET ascendo_cli)
  add_test(NAME install_cli_anywhere
    COMMAND ${CMAKE_COMMAND}
      -DPREFIX=${ASCENDO_TEST_PREFIX}
      -DCASE=${PROJECT_SOURCE_DIR}/tests/data/two_stage_install.toml
      -DTABLE=${PROJECT_SOURCE_DIR}/tests/data/two_stage_install_cd.csv
      -P ${CMAKE_CURRENT_LIST_DIR}/run_installed_cli.cmake)
  set_tests_properties(install_cli_anywhere PROPERTIES FIXTURES_REQUIRED ascendo_installed
    PASS_REGULAR_EXPRESSION "installed ascendo ok" TIMEOUT 300)
endif()
