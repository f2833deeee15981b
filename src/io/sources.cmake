# ascendo::io: case files (toml++), the data embedded in the library, and the CSV,
# JSON and TOML documents of results (nlohmann_json, public: its json type is in
# the headers). The data search path and the optimiser's fits found or made (Ceres,
# private: ascendo::fit).
set(ASCENDO_EMBEDDED_FILES data/cases/paper_guajira.toml data/aero/cd_paper.csv
  data/fits/atmosphere_ardc1959.json data/fits/atmosphere_us1976.json data/fits/cd_paper.json)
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
    ${PROJECT_SOURCE_DIR}/src/io/data_path.cpp
    ${PROJECT_SOURCE_DIR}/src/io/optimiser_fits.cpp
    ${PROJECT_SOURCE_DIR}/src/io/case_keys.cpp
    ${PROJECT_SOURCE_DIR}/src/io/territories.cpp
    ${PROJECT_SOURCE_DIR}/src/io/dispersion_json.cpp
    ${PROJECT_SOURCE_DIR}/src/io/dispersion_study.cpp
    ${PROJECT_SOURCE_DIR}/src/io/optimize_report.cpp
    ${PROJECT_SOURCE_DIR}/src/io/payload_map_report.cpp
    ${PROJECT_SOURCE_DIR}/src/io/trajectory_csv.cpp
    ${PROJECT_SOURCE_DIR}/src/io/toml_limits.cpp
    ${PROJECT_SOURCE_DIR}/src/io/simulation_json.cpp
    ${PROJECT_SOURCE_DIR}/src/io/sizing_json.cpp
    ${PROJECT_SOURCE_DIR}/src/io/vehicle_toml.cpp
    ${PROJECT_SOURCE_DIR}/src/io/oem.cpp
    ${PROJECT_SOURCE_DIR}/src/io/kml.cpp
    ${PROJECT_SOURCE_DIR}/src/io/footprint_kml.cpp
    ${PROJECT_SOURCE_DIR}/src/io/table_csv.cpp
    ${PROJECT_BINARY_DIR}/generated/embedded_data.cpp
  PUBLIC ascendo::sim ascendo::fit_models ascendo::opt nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus ascendo::fit ${CMAKE_DL_LIBS})
# The installed data relative to the installed bin/ and lib/ (so that an installed
# tree can be moved), and the build tree's library directory and source data, for
# runs from the build tree (src/io/data_path.cpp).
file(RELATIVE_PATH _ascendo_bin_to_data ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/ascendo)
file(RELATIVE_PATH _ascendo_lib_to_data ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/ascendo)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/io/data_path.cpp PROPERTIES COMPILE_DEFINITIONS
  "ASCENDO_BINDIR_TO_DATADIR=\"${_ascendo_bin_to_data}\";ASCENDO_LIBDIR_TO_DATADIR=\"${_ascendo_lib_to_data}\";ASCENDO_BUILD_LIBRARY_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\";ASCENDO_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\"")
target_link_libraries(ascendo_all INTERFACE ascendo::io)

# ERFA (the IAU SOFA routines; Debian liberfa-dev) places the simulator's frame on the
# sky for the CCSDS OEM export (src/io/oem.cpp). Optional: without it the library
# builds and `simulate --oem` says what is missing. Private to ascendo::io.
# -DASCENDO_USE_ERFA=OFF builds without it even where it is installed.
option(ASCENDO_USE_ERFA "Use ERFA, when found, for the CCSDS OEM export" ON)
if(ASCENDO_USE_ERFA)
  pkg_check_modules(ERFA QUIET IMPORTED_TARGET erfa)
endif()
if(NOT ASCENDO_USE_ERFA)
  set(ASCENDO_HAVE_ERFA OFF)
elseif(ERFA_FOUND)
  target_link_libraries(ascendo_io PRIVATE PkgConfig::ERFA)
  set(ASCENDO_HAVE_ERFA ON)
else()
  find_path(ASCENDO_ERFA_INCLUDE erfa.h)
  find_library(ASCENDO_ERFA_LIBRARY erfa)
  if(ASCENDO_ERFA_INCLUDE AND ASCENDO_ERFA_LIBRARY)
    target_include_directories(ascendo_io PRIVATE ${ASCENDO_ERFA_INCLUDE})
    target_link_libraries(ascendo_io PRIVATE ${ASCENDO_ERFA_LIBRARY})
    set(ASCENDO_HAVE_ERFA ON)
  else()
    set(ASCENDO_HAVE_ERFA OFF)
  endif()
endif()
if(ASCENDO_HAVE_ERFA)
  target_compile_definitions(ascendo_io PRIVATE ASCENDO_HAVE_ERFA=1)
  message(STATUS "ascendo: ERFA found: CCSDS OEM export (simulate --oem) enabled")
else()
  message(STATUS "ascendo: no ERFA (not found, or ASCENDO_USE_ERFA=OFF): simulate --oem disabled")
endif()
