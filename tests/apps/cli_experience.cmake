# The command line itself: --version, unknown commands, progress lines.
if(TARGET ascendo_cli)
  # `ascendo --version` against the versions CMake found the libraries at (their package
  # files and pkg-config, not the headers the program reads); any Ipopt version when
  # ASCENDO_IPOPT_DIR bypasses pkg-config.
  set(_v "[0-9]+\\.[0-9]+\\.[0-9]+")
  foreach(_lib IPOPT SUNDIALS Ceres Eigen3)
    set(_re_${_lib} "${_v}")
    if(DEFINED ${_lib}_VERSION AND NOT "${${_lib}_VERSION}" STREQUAL "")
      string(REPLACE "." "\\." _re_${_lib} "${${_lib}_VERSION}")
    endif()
  endforeach()
  string(REPLACE "." "\\." _re_ascendo "${PROJECT_VERSION}")
  add_test(NAME cli_version
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;--version" -DRC=0
      "-DREGEX=^ascendo ${_re_ascendo} \\(commit ([0-9a-f]+|unknown)\\)\nbuilt with Ipopt ${_re_IPOPT}, SUNDIALS ${_re_SUNDIALS}, Ceres ${_re_Ceres}, Eigen ${_re_Eigen3}\n"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

  # Unknown commands: exit 2, the word named, the commands listed, the nearest one given
  # (edit distances worked by hand: bogus is 4 from models, 5 from sweep, size and fit).
  set(_commands "commands: simulate, sweep, disperse, calibrate, models, size, fit, optimize")
  add_test(NAME cli_unknown_command_bogus
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;bogus" -DRC=2
      "-DREGEX='bogus' is not a command \\(the nearest is 'models'\\)\n${_commands}"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  foreach(_typo "simulat=simulate" "optimise=optimize" "swpee=sweep" "calib=calibrate")
    string(REPLACE "=" ";" _pair "${_typo}")
    list(GET _pair 0 _word)
    list(GET _pair 1 _meant)
    add_test(NAME cli_unknown_command_${_word}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;${_word};--json" -DRC=2
        "-DREGEX='${_word}' is not a command; did you mean '${_meant}'\\?"
        -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  endforeach()
  add_test(NAME cli_no_command
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>" -DRC=2 "-DREGEX=no command given\n${_commands}"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  # Every command's --help ends with the exit statuses; optimize's describes its modes.
  foreach(_cmd simulate sweep calibrate models size fit optimize)
    add_test(NAME cli_help_exit_status_${_cmd}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;${_cmd};--help" -DRC=0
        "-DREGEX=Exit status:\n  0  success.*\n  2  bad input.*\n  3  "
        -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  endforeach()
  add_test(NAME cli_help_optimize_modes
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--help" -DRC=0
      "-DREGEX=--target K=V    orbit elements.*--maximize payload.*--steer-from kick.*--coast-max S.*--cutoff STAGE=S.*--max-q-kpa.*--export-guess FILE.*  4  verification failure"
      -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

  # Progress lines on stderr (a pipe here: plain lines), the JSON on stdout intact.
  set(_check ${ASCENDO_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/progress_check.py)
  add_test(NAME cli_optimize_progress
    COMMAND ${_check} --kind optimize -- $<TARGET_FILE:ascendo_cli> optimize --json --progress
      --fits ${PROJECT_SOURCE_DIR}/data/fits)
  # A free payload solves again from the new start: solves counted, iterations restart.
  add_test(NAME cli_optimize_progress_payload
    COMMAND ${_check} --kind optimize -- $<TARGET_FILE:ascendo_cli> optimize --json --progress
      --fits ${PROJECT_SOURCE_DIR}/data/fits --maximize payload)
  add_test(NAME cli_sweep_progress
    COMMAND ${_check} --kind sweep --count 7 -- $<TARGET_FILE:ascendo_cli> sweep --json --progress --azimuths 0:90:15)
  add_test(NAME cli_sweep_progress_list
    COMMAND ${_check} --kind sweep --count 3 -- $<TARGET_FILE:ascendo_cli> sweep --json --progress --azimuths 10,47.5,80)
  # Not a terminal and no --progress: no progress line.
  add_test(NAME cli_sweep_no_progress_off_a_terminal
    COMMAND ${_check} --kind none -- $<TARGET_FILE:ascendo_cli> sweep --json --azimuths 0:90:45)
  add_test(NAME cli_calibrate_progress
    COMMAND ${_check} --kind calibrate -- $<TARGET_FILE:ascendo_cli> calibrate --json --progress)
  add_test(NAME cli_progress_flags_exclusive
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;sweep;--progress;--no-progress" -DRC=2
      "-DREGEX=--progress excludes --no-progress" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
endif()
