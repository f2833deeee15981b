# ascendo::io: case files (toml++), the data embedded in the library, and the CSV,
# JSON and TOML documents of results (nlohmann_json, public: its json type is in
# the headers).
set(ASCENDO_EMBEDDED_FILES data/cases/paper_guajira.toml data/aero/cd_paper.csv)
set(ASCENDO_EMBEDDED_DEPENDS "")
foreach(f IN LISTS ASCENDO_EMBEDDED_FILES)
  list(APPEND ASCENDO_EMBEDDED_DEPENDS ${PROJECT_SOURCE_DIR}/${f})
endforeach()
string(REPLACE ";" "|" ASCENDO_EMBEDDED_LIST "${ASCENDO_EMBEDDED_FILES}")
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated/embedded_data.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${PROJECT_BINARY_DIR}/generated/embedded_data.cpp
    -DROOT=${PROJECT_SOURCE_DIR} "-DFILES=${ASCENDO_EMBEDDED_LIST}"
    -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${ASCENDO_EMBEDDED_DEPENDS} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding data files" VERBATIM)
ascendo_library(ascendo_io io
  SOURCES
    ${PROJECT_SOURCE_DIR}/src/io/case_file.cpp
    ${PROJECT_SOURCE_DIR}/src/io/case_keys.cpp
    ${PROJECT_SOURCE_DIR}/src/io/optimize_report.cpp
    ${PROJECT_SOURCE_DIR}/src/io/trajectory_csv.cpp
    ${PROJECT_SOURCE_DIR}/src/io/toml_limits.cpp
    ${PROJECT_SOURCE_DIR}/src/io/simulation_json.cpp
    ${PROJECT_SOURCE_DIR}/src/io/sizing_json.cpp
    ${PROJECT_SOURCE_DIR}/src/io/vehicle_toml.cpp
    ${PROJECT_BINARY_DIR}/generated/embedded_data.cpp
  PUBLIC ascendo::sim ascendo::fit_models ascendo::opt nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
target_link_libraries(ascendo_all INTERFACE ascendo::io)
