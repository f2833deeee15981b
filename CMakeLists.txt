cmake_minimum_required(VERSION 3.20)
project(ascendo VERSION 0.1.0 DESCRIPTION "Launch-vehicle ascent design" LANGUAGES CXX)

option(ASCENDO_BUILD_TESTS "Build the ctest validation suite" ON)
option(ASCENDO_BUILD_APPS "Build the command-line tools" ON)
option(ASCENDO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The Python extension module (python/; pybind11). `pip install .` turns it on and
# links the libraries statically into the module (pyproject.toml).
option(ASCENDO_BUILD_PYTHON "Build the Python extension module ascendo._ascendo" OFF)
set(ASCENDO_LIBRARY_TYPE SHARED CACHE STRING "SHARED or STATIC: how the compiled ascendo libraries are built")
set_property(CACHE ASCENDO_LIBRARY_TYPE PROPERTY STRINGS SHARED STATIC)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- dependencies (Debian packages; nothing is downloaded) -------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# SUNDIALS 6.4 to 6.x: the 6.x interface (SUNContext_Create(void* comm, ...), changed
# in 7.0), built and tested with 6.4.1. The 6.x releases after 6.4 integrate on the
# serial vector (ASCENDO_FIXED_NVECTOR below).
find_package(SUNDIALS 6.4...<7 REQUIRED)
# CVODE Adams integrates on a fixed-size N_Vector (src/sim/ode_integrator.cpp) that
# copies the serial vector's kernels and fills the operation table of SUNDIALS 6.4, the
# release it was checked against bit for bit (tests/sim/test_fixed_nvector.cpp). It is
# ON by default for 6.4.x only; OFF, or any other release, uses N_VNew_Serial.
if(SUNDIALS_VERSION VERSION_GREATER_EQUAL 6.4 AND SUNDIALS_VERSION VERSION_LESS 6.5)
  set(ASCENDO_FIXED_NVECTOR_VERIFIED ON)
else()
  set(ASCENDO_FIXED_NVECTOR_VERIFIED OFF)
endif()
option(ASCENDO_FIXED_NVECTOR "Integrate CVODE Adams on the fixed-size N_Vector (SUNDIALS 6.4 only)"
  ${ASCENDO_FIXED_NVECTOR_VERIFIED})
if(ASCENDO_FIXED_NVECTOR AND NOT ASCENDO_FIXED_NVECTOR_VERIFIED)
  message(WARNING "ascendo: the fixed-size N_Vector was checked against SUNDIALS 6.4 only, "
                  "not ${SUNDIALS_VERSION}; integrating on SUNDIALS' serial vector")
endif()
if(ASCENDO_FIXED_NVECTOR AND ASCENDO_FIXED_NVECTOR_VERIFIED)
  set(ASCENDO_FIXED_NVECTOR_ACTIVE ON)
else()
  set(ASCENDO_FIXED_NVECTOR_ACTIVE OFF)
endif()
message(STATUS "ascendo: SUNDIALS ${SUNDIALS_VERSION}, fixed-size N_Vector ${ASCENDO_FIXED_NVECTOR_ACTIVE}")
find_package(Ceres 2.0 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
# GeographicLib (Debian libgeographiclib-dev ships geographiclib.pc): geodesy on the
# WGS 84 ellipsoid, private to the simulator's shared library (src/sim/geodesy.cpp).
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
# Ipopt: Debian's build through pkg-config, or another build of the user's choice
# (a newer release, one with the HSL solvers, ...) with ASCENDO_IPOPT_DIR pointing at
# a directory that holds libipopt.so (directly or under lib/) and the headers under
# include/coin-or (Ipopt 3.14's layout) or include/coin.
set(ASCENDO_IPOPT_DIR "" CACHE PATH "Use the Ipopt build in this directory instead of pkg-config's")
if(NOT "${ASCENDO_IPOPT_DIR}" STREQUAL "${ASCENDO_IPOPT_DIR_FOUND}")
  # A new directory: look again instead of keeping the cached results.
  unset(ASCENDO_IPOPT_INCLUDE CACHE)
  unset(ASCENDO_IPOPT_LIBRARY CACHE)
endif()
set(ASCENDO_IPOPT_DIR_FOUND "${ASCENDO_IPOPT_DIR}" CACHE INTERNAL "")
if(ASCENDO_IPOPT_DIR)
  find_path(ASCENDO_IPOPT_INCLUDE IpTNLP.hpp
    PATHS ${ASCENDO_IPOPT_DIR}/include/coin-or ${ASCENDO_IPOPT_DIR}/include/coin NO_DEFAULT_PATH)
  find_library(ASCENDO_IPOPT_LIBRARY NAMES ipopt libipopt.so.3
    PATHS ${ASCENDO_IPOPT_DIR} ${ASCENDO_IPOPT_DIR}/lib NO_DEFAULT_PATH)
  if(NOT ASCENDO_IPOPT_INCLUDE OR NOT ASCENDO_IPOPT_LIBRARY)
    message(FATAL_ERROR "ASCENDO_IPOPT_DIR=${ASCENDO_IPOPT_DIR}: no IpTNLP.hpp under "
                        "include/coin-or or include/coin, or no libipopt.so beside it or in lib/")
  endif()
  add_library(ascendo_ipopt_external SHARED IMPORTED)
  set_target_properties(ascendo_ipopt_external PROPERTIES
    IMPORTED_LOCATION ${ASCENDO_IPOPT_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${ASCENDO_IPOPT_INCLUDE})
  if(ASCENDO_IPOPT_INCLUDE MATCHES "/coin$")
    # Ipopt before 3.14 (include/coin) needs the define its pkg-config file carries.
    set_property(TARGET ascendo_ipopt_external PROPERTY INTERFACE_COMPILE_DEFINITIONS HAVE_CSTDDEF)
  endif()
  add_library(PkgConfig::IPOPT ALIAS ascendo_ipopt_external)
  message(STATUS "ascendo: Ipopt from ${ASCENDO_IPOPT_LIBRARY} (headers ${ASCENDO_IPOPT_INCLUDE})")
else()
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()

# Warnings for ascendo's own translation units only.
set(ASCENDO_WARNING_FLAGS -Wall -Wextra -Wpedantic)

# Sanitizers for every target of this build (libraries, tools, tests, fuzzers), e.g.
# -DASCENDO_SANITIZE=address,undefined. Undefined behaviour stops the program instead of
# being reported and passed over, so a test fails on the first report.
set(ASCENDO_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for all targets (empty: none)")
if(ASCENDO_SANITIZE)
  set(ASCENDO_SANITIZE_FLAGS -fsanitize=${ASCENDO_SANITIZE} -fno-omit-frame-pointer)
  if(ASCENDO_SANITIZE MATCHES "undefined")
    list(APPEND ASCENDO_SANITIZE_FLAGS -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${ASCENDO_SANITIZE_FLAGS})
  add_link_options(${ASCENDO_SANITIZE_FLAGS})
  message(STATUS "ascendo: sanitizers ${ASCENDO_SANITIZE}")
endif()

# ---- ascendo::core: header-only models and dynamics (Eigen only) ------------
add_library(ascendo_core INTERFACE)
add_library(ascendo::core ALIAS ascendo_core)
set_target_properties(ascendo_core PROPERTIES EXPORT_NAME core)
target_include_directories(ascendo_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ascendo_core INTERFACE Eigen3::Eigen)
target_compile_features(ascendo_core INTERFACE cxx_std_17)

# Compiled parts are listed by name (no globbing), one library per backend.
include(cmake/ascendo_sources.cmake)

# ---- install and package ----------------------------------------------------
install(DIRECTORY include/ascendo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The documents the public headers refer to (docs/model.md, ...), in share/doc/ascendo.
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(TARGETS ${ASCENDO_EXPORTED_TARGETS} ascendo_core
  EXPORT ascendoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT ascendoTargets NAMESPACE ascendo::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ascendo)
# ascendo_DATA_DIR: the installed data (share/ascendo), relative to the package's
# location so that the installation can be moved.
set(ASCENDO_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ascendo)
configure_package_config_file(cmake/ascendoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ascendoConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ascendo
  PATH_VARS ASCENDO_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ascendoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ascendoConfig.cmake
  ${PROJECT_BINARY_DIR}/ascendoConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ascendo)
install(DIRECTORY data/ DESTINATION ${ASCENDO_INSTALL_DATADIR})

if(ASCENDO_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(ASCENDO_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ASCENDO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ASCENDO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
