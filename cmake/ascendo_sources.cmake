# Compiled ascendo libraries. Each backend lives in its own shared library so that
# a consumer links only what it uses, and backend headers stay private to src/.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(ASCENDO_EXPORTED_TARGETS "")

function(ascendo_library name export_name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${ASCENDO_LIBRARY_TYPE} ${ARG_SOURCES})
  add_library(ascendo::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name}
    OUTPUT_NAME ${name} VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_link_libraries(${name} PUBLIC ascendo::core ${ARG_PUBLIC}
    PRIVATE ${ARG_PRIVATE})
  target_compile_options(${name} PRIVATE ${ASCENDO_WARNING_FLAGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  set(ASCENDO_EXPORTED_TARGETS ${ASCENDO_EXPORTED_TARGETS} ${name} PARENT_SCOPE)
endfunction()

# ascendo::ascendo: everything.
add_library(ascendo_all INTERFACE)
add_library(ascendo::ascendo ALIAS ascendo_all)
set_target_properties(ascendo_all PROPERTIES EXPORT_NAME ascendo)
target_link_libraries(ascendo_all INTERFACE ascendo::core)
list(APPEND ASCENDO_EXPORTED_TARGETS ascendo_all)

# One file per compiled library; each calls ascendo_library() and then
# target_link_libraries(ascendo_all INTERFACE ascendo::<name>).
include(${PROJECT_SOURCE_DIR}/src/sim/sources.cmake OPTIONAL)
include(${PROJECT_SOURCE_DIR}/src/io/sources.cmake OPTIONAL)
include(${PROJECT_SOURCE_DIR}/src/fit/sources.cmake OPTIONAL)
include(${PROJECT_SOURCE_DIR}/src/opt/sources.cmake OPTIONAL)
include(${PROJECT_SOURCE_DIR}/src/mpi/sources.cmake OPTIONAL)
