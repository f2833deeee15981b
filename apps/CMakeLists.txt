find_package(CLI11 REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/ascendo/sources.cmake)
# `ascendo --version`: the commit of the source tree, read once at configure time. Git is
# optional: without it, or outside a checkout (a release tarball), the commit is "unknown".
set(ASCENDO_GIT_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE _git_rc OUTPUT_VARIABLE _git_commit
    ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_git_rc EQUAL 0 AND _git_commit MATCHES "^[0-9a-f]+$")
    set(ASCENDO_GIT_COMMIT ${_git_commit})
    # Configure again when HEAD moves (a commit, a checkout), so the commit stays current:
    # watch HEAD and the branch it points to (absent when the branch is packed).
    execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _branch ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(_paths --git-path HEAD)
    if(_branch)
      list(APPEND _paths --git-path ${_branch})
    endif()
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse ${_paths}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _watch ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(REPLACE "\n" ";" _watch "${_watch}")
    foreach(_f IN LISTS _watch)
      if(NOT IS_ABSOLUTE ${_f})
        set(_f ${PROJECT_SOURCE_DIR}/${_f})
      endif()
      if(EXISTS ${_f})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_f})
      endif()
    endforeach()
  endif()
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ascendo/version.hpp.in
  ${PROJECT_BINARY_DIR}/generated/ascendo_version.hpp @ONLY)
# The commands as a static library (ascendo::cli::run), shared by the executable and the
# CLI fuzzer (tests/fuzz/).
add_library(ascendo_cli_lib STATIC ${ASCENDO_CLI_SOURCES})
target_link_libraries(ascendo_cli_lib PUBLIC ascendo::ascendo CLI11::CLI11
  nlohmann_json::nlohmann_json)
# Built with MPI, `ascendo disperse` runs on the MPI world when an MPI launcher starts it
# (docs/dispersions-cluster.md); ascendo::mpi defines ASCENDO_WITH_MPI=1.
if(TARGET ascendo_mpi)
  target_link_libraries(ascendo_cli_lib PUBLIC ascendo::mpi)
endif()
target_include_directories(ascendo_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ascendo
  PRIVATE ${PROJECT_BINARY_DIR}/generated)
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
