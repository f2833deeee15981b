# The Python package (python/; docs/python.md): its pytest suite on the module of this
# build tree (-DASCENDO_BUILD_PYTHON=ON), compared with this build's `ascendo`.
# scripts/run-tests.sh also runs the suite on the package that `pip install .` makes.
if(ASCENDO_BUILD_PYTHON AND TARGET ascendo_cli)
  add_test(NAME python_package
    COMMAND ${ASCENDO_PYTHON_MODULE_INTERPRETER} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR})
  set_tests_properties(python_package PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ASCENDO_CLI=$<TARGET_FILE:ascendo_cli>"
    LABELS python TIMEOUT 300)
endif()
