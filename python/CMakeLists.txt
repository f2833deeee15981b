# ascendo._ascendo, the extension module of the Python package (python/ascendo/),
# built with pybind11 (Debian pybind11-dev) against the compiled ascendo libraries.
#
# In a build tree (-DASCENDO_BUILD_PYTHON=ON) the package is assembled in
# <build>/python/ascendo (PYTHONPATH=<build>/python), linked to the build's libraries.
# `pip install .` (scikit-build-core, pyproject.toml) builds the libraries static,
# links them into the module and installs the module, the figure tool and data/
# into the wheel (component "python"); the Python sources come from python/ascendo.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
# The interpreter the module is built for runs its tests (tests/python/tests.cmake).
set(ASCENDO_PYTHON_MODULE_INTERPRETER ${Python_EXECUTABLE} CACHE INTERNAL "")

pybind11_add_module(ascendo_python MODULE NO_EXTRAS
  ${CMAKE_CURRENT_LIST_DIR}/src/module.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/mission.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/flight.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/optimize.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/sizing_fits.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/disperse.cpp)
set_target_properties(ascendo_python PROPERTIES
  OUTPUT_NAME _ascendo
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ascendo)
target_link_libraries(ascendo_python PRIVATE ascendo::io ascendo::opt ascendo::sim ascendo::fit)
target_compile_options(ascendo_python PRIVATE ${ASCENDO_WARNING_FLAGS})
# ascendo._ascendo.library_type: "SHARED" (the build tree's libraries, those of the
# command line) or "STATIC" (a copy compiled into the module, as `pip install .` makes it).
target_compile_definitions(ascendo_python PRIVATE ASCENDO_LIBRARY_TYPE_NAME="${ASCENDO_LIBRARY_TYPE}")

# The package's Python files beside the module in the build tree, and the figure
# tool (tools/plot/ascendo_plot.py) as ascendo/_figures.py, which ascendo.plot uses.
set(ASCENDO_PYTHON_FILES __init__.py _ascendo.pyi plot.py py.typed)
set(_copied "")
foreach(f IN LISTS ASCENDO_PYTHON_FILES)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ascendo/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_LIST_DIR}/ascendo/${f} ${CMAKE_CURRENT_BINARY_DIR}/ascendo/${f}
    DEPENDS ${CMAKE_CURRENT_LIST_DIR}/ascendo/${f} VERBATIM)
  list(APPEND _copied ${CMAKE_CURRENT_BINARY_DIR}/ascendo/${f})
endforeach()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ascendo/_figures.py
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/tools/plot/ascendo_plot.py
    ${CMAKE_CURRENT_BINARY_DIR}/ascendo/_figures.py
  DEPENDS ${PROJECT_SOURCE_DIR}/tools/plot/ascendo_plot.py VERBATIM)
add_custom_target(ascendo_python_files ALL DEPENDS ${_copied} ${CMAKE_CURRENT_BINARY_DIR}/ascendo/_figures.py)
add_dependencies(ascendo_python ascendo_python_files)

if(SKBUILD)
  install(TARGETS ascendo_python LIBRARY DESTINATION ascendo COMPONENT python)
  install(FILES ${PROJECT_SOURCE_DIR}/tools/plot/ascendo_plot.py DESTINATION ascendo RENAME _figures.py
    COMPONENT python)
  # The data search path of an installed module: share/ascendo beside it
  # (CMAKE_INSTALL_LIBDIR=ascendo, CMAKE_INSTALL_DATADIR=ascendo/share in pyproject.toml).
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ascendo COMPONENT python
    PATTERN "__pycache__" EXCLUDE)
endif()
