# `ascendo simulate` with the exponential atmosphere's [models] keys: accepted with
# atmosphere = "exponential", refused with exit status 2 naming the file and key with
# any other atmosphere or out of range. The cases are the paper's with its [models]
# line replaced, written to the build tree when CMake configures.
if(TARGET ascendo_cli)
  set(_paper ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_paper})
  file(READ ${_paper} _text)
  string(REPLACE "../aero/cd_paper.csv" "${PROJECT_SOURCE_DIR}/data/aero/cd_paper.csv" _text "${_text}")
  set(_dir ${PROJECT_BINARY_DIR}/cli-exponential)
  # name | [models] lines | expected exit status | expected output
  set(_runs
    "flies|atmosphere = \"exponential\"\nexponential_rho0_kgpm3 = 1.6\nexponential_scale_height_m = 6300\nexponential_temperature_K = 240|0|max q"
    "other_model|atmosphere = \"us1976\"\nexponential_scale_height_m = 6300|2|other_model.toml: models.exponential_scale_height_m: only with atmosphere = \"exponential\" \\(this case's atmosphere is \"us1976\"\\)"
    "default_model|exponential_rho0_kgpm3 = 1.6|2|default_model.toml: models.exponential_rho0_kgpm3: only with atmosphere = \"exponential\" \\(this case's atmosphere is \"ardc1959\"\\)"
    "range|atmosphere = \"exponential\"\nexponential_temperature_K = 0|2|range.toml: models.exponential_temperature_K: must lie in \\[1, 10000\\] K, got 0")
  foreach(_run IN LISTS _runs)
    string(REPLACE "|" ";" _parts "${_run}")
    list(GET _parts 0 _name)
    list(GET _parts 1 _models)
    list(GET _parts 2 _rc)
    list(GET _parts 3 _regex)
    string(REPLACE "\\n" "\n" _models "${_models}")
    string(REGEX REPLACE "\natmosphere = \"ardc1959\"[^\n]*" "\n${_models}" _case "${_text}")
    file(WRITE ${_dir}/${_name}.toml "${_case}")
    add_test(NAME cli_exponential_atmosphere_${_name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;simulate;${_dir}/${_name}.toml" -DRC=${_rc}
        "-DREGEX=${_regex}" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  endforeach()
endif()
