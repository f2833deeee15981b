# The numbers of docs/reproduction.md and docs/optimizer.md against the commands that
# make them (tests/docs/check_docs.py: every marked number must equal the command's
# value rounded to the printed digits, and every block with numbers must be marked
# checked or say why not). About 30 commands, two at a time.
if(TARGET ascendo_cli)
  find_program(ASCENDO_PYTHON NAMES python3 REQUIRED)
  add_test(NAME docs_numbers_match_commands
    COMMAND ${ASCENDO_PYTHON} ${PROJECT_SOURCE_DIR}/tests/docs/check_docs.py
      --ascendo $<TARGET_FILE:ascendo_cli> --source ${PROJECT_SOURCE_DIR}
      docs/reproduction.md docs/optimizer.md)
  set_tests_properties(docs_numbers_match_commands PROPERTIES TIMEOUT 300 LABELS docs PROCESSORS 2)
endif()
# The checker itself, on small documents with a stand-in for ascendo: wrong, edited and
# unmarked numbers must fail.
if(ASCENDO_PYTHON)
  add_test(NAME docs_checker_self_test
    COMMAND ${ASCENDO_PYTHON} ${PROJECT_SOURCE_DIR}/tests/docs/test_check_docs.py)
endif()
# Every file a public header names (headers, docs/, data/) exists in the source tree,
# and docs/ is installed; the checker itself on a scratch tree with each kind broken.
find_program(ASCENDO_PYTHON NAMES python3)
if(ASCENDO_PYTHON)
  add_test(NAME header_references_exist
    COMMAND ${ASCENDO_PYTHON} ${PROJECT_SOURCE_DIR}/tests/docs/check_header_refs.py
      --source ${PROJECT_SOURCE_DIR})
  add_test(NAME header_references_checker_self_test
    COMMAND ${ASCENDO_PYTHON} ${PROJECT_SOURCE_DIR}/tests/docs/check_header_refs.py --self-test)
  set_tests_properties(header_references_exist header_references_checker_self_test PROPERTIES LABELS docs)
endif()
