find_package(CLI11 REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/ascendo/sources.cmake)
# The commands as a static library (ascendo::cli::run), shared by the executable and the
# CLI fuzzer (tests/fuzz/).
add_library(ascendo_cli_lib STATIC ${ASCENDO_CLI_SOURCES})
target_link_libraries(ascendo_cli_lib PUBLIC ascendo::ascendo CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_include_directories(ascendo_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ascendo)
target_compile_options(ascendo_cli_lib PRIVATE ${ASCENDO_WARNING_FLAGS})
add_executable(ascendo_cli ${CMAKE_CURRENT_SOURCE_DIR}/ascendo/entry.cpp)
set_target_properties(ascendo_cli PROPERTIES OUTPUT_NAME ascendo
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(ascendo_cli PRIVATE ascendo_cli_lib)
target_compile_options(ascendo_cli PRIVATE ${ASCENDO_WARNING_FLAGS})
install(TARGETS ascendo_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The figure tool beside the executable: bin/ascendo-plot finds bin/ascendo next to
# itself (its Python packages: scripts/install-python-deps.sh).
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot/ascendo_plot.py DESTINATION ${CMAKE_INSTALL_BINDIR}
  RENAME ascendo-plot)
