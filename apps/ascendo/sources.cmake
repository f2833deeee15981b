# Sources of the `ascendo` commands (ascendo_cli_lib): main.cpp (ascendo::cli::run) plus one file per subcommand.
set(ASCENDO_CLI_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/main.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cli_input.cpp
  ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_models.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_simulate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_disperse.cpp
  ${CMAKE_CURRENT_LIST_DIR}/exports.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_calibrate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_size.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_fit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_optimize.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_payload_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_schema.cpp
)
