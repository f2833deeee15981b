# Hostile input to the `ascendo` executable, one test per class (tests/apps/
# hostile_cli.cmake generates the files in the build tree and checks each run).
# docs/reliability.md, "Hostile input", tabulates the classes and outcomes.
if(TARGET ascendo_cli)
  foreach(mode deep_keys not_regular leak case_ranges flags outputs)
    add_test(NAME cli_hostile_${mode}
      COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:ascendo_cli> -DSRC=${PROJECT_SOURCE_DIR}
        -DWORK=${PROJECT_BINARY_DIR}/cli-hostile-${mode} -DMODE=${mode}
        -P ${CMAKE_CURRENT_LIST_DIR}/hostile_cli.cmake)
    set_tests_properties(cli_hostile_${mode} PROPERTIES TIMEOUT 600)
  endforeach()
endif()
