# The Python package (python/; docs/python.md): its pytest suite on the module of this
# build tree (-DASCENDO_BUILD_PYTHON=ON), compared with this build's `ascendo`, one
# entry per test file. scripts/test-python-package.sh runs the same suite on the
# package that `pip install .` makes.
if(ASCENDO_BUILD_PYTHON AND TARGET ascendo_cli)
  foreach(part cli_equal errors trajectory threads plot docs disperse)
    add_test(NAME python_${part}
      COMMAND ${ASCENDO_PYTHON_MODULE_INTERPRETER} -m pytest -q -p no:cacheprovider
        ${CMAKE_CURRENT_LIST_DIR}/test_${part}.py)
    set_tests_properties(python_${part} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ASCENDO_CLI=$<TARGET_FILE:ascendo_cli>"
      LABELS python TIMEOUT 300)
  endforeach()
  # The speed-up of threads is measured on an otherwise idle machine.
  set_tests_properties(python_threads PROPERTIES RUN_SERIAL TRUE)
endif()
