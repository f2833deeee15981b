# `ascendo optimize` on the single mission model (issue: one mission, one physics):
# steering free from lift-off, a vehicle with lift, exact models (constant Cd,
# exponential atmosphere from the case's keys) without any fit file, and the refusals
# of the options that the pipeline cannot honour. The cases are the paper's with
# lines replaced, written to the build tree when CMake configures.
if(TARGET ascendo_cli)
  set(_paper ${PROJECT_SOURCE_DIR}/data/cases/paper_guajira.toml)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_paper})
  file(READ ${_paper} _text)
  string(REPLACE "\"../aero/cd_paper.csv\"" "\"${PROJECT_SOURCE_DIR}/data/aero/cd_paper.csv\"" _text "${_text}")
  set(_dir ${PROJECT_BINARY_DIR}/cli-mission-model)
  file(MAKE_DIRECTORY ${_dir}/no-fits)
  # CL = 0.1 (lift towards the local vertical at zero angle of attack).
  string(REGEX REPLACE "\ncl = 0.0[^\n]*" "\ncl = 0.1" _lift "${_text}")
  file(WRITE ${_dir}/lift.toml "${_lift}")
  # Exact models: a constant Cd and the exponential atmosphere with the case's parameters.
  string(REGEX REPLACE "\ncd_table = [^\n]*" "\ncd_constant = 0.3" _exact "${_text}")
  string(REGEX REPLACE "\natmosphere = \"ardc1959\"[^\n]*"
    "\natmosphere = \"exponential\"\nexponential_rho0_kgpm3 = 1.2\nexponential_scale_height_m = 7000.0" _exact "${_exact}")
  file(WRITE ${_dir}/exact.toml "${_exact}")

  # Steering free from t = 0 reaches Table 3 (re-flown within 0.5 km, 0.5 m/s, 0.02
  # deg) at a lower steering cost than the start after the kick (1.75557 rad^2 s,
  # docs/optimizer.md): measured 1.74713, so 1.7471 +- 0.008 stays below it.
  ascendo_cli_json(cli_optimize_steer_from_liftoff
    ARGS optimize --json --fits ${_fits} --steer-from liftoff
    EXPECT "status==solved" "steer_from==liftoff" "start_time_s=0~1e-12"
    "resimulated.injection.r_km=6649.7~0.5" "resimulated.injection.inertial_speed_mps=8041.57~0.5"
    "resimulated.injection.inertial_flight_angle_deg=90.94~0.02" "objective=1.7471~0.008")
  # A vehicle with lift optimises; its re-flight lands as close to the collocation as
  # the paper case's (20 m, 12 mm/s): measured 22 m and 15 mm/s from Table 3's
  # collocation values, bounded here at 50 m and 0.03 m/s.
  ascendo_cli_json(cli_optimize_with_lift
    ARGS optimize ${_dir}/lift.toml --json --fits ${_fits}
    EXPECT "status==solved" "injection.r_km=6649.7~1e-6"
    "resimulated.injection.r_km=6649.7~0.05" "resimulated.injection.inertial_speed_mps=8041.57~0.03")
  # Exact models need no fit file (an empty --fits directory): solved and verified.
  ascendo_cli_json(cli_optimize_exact_models_without_fits
    ARGS optimize ${_dir}/exact.toml --json --fits ${_dir}/no-fits
    EXPECT "status==solved"
    "models.atmosphere==exponential atmosphere (rho0 1.2 kg/m3, scale height 7000 m, T 288.15 K)"
    "resimulated.injection.r_km=6649.7~1")

  function(ascendo_cli_refuse name regex)
    add_test(NAME cli_optimize_${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ascendo_cli>;optimize;--fits;${_fits};${ARGN}" -DRC=2
        "-DREGEX=${regex}" -P ${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
  endfunction()
  ascendo_cli_refuse(bad_steer_from "--steer-from: expected kick or liftoff, got 'pad'" --steer-from pad)
  ascendo_cli_refuse(export_payload_after_kick "--export-guess: the export format ascendo-ascent-problem/2 .*cannot describe a maximum payload after the kick"
    --target circular_km=300 --maximize payload --export-guess ${_dir}/never.json)
  ascendo_cli_refuse(export_radau "--export-guess: the export format ascendo-ascent-problem/2 .*cannot describe Radau collocation"
    --collocation radau --export-guess ${_dir}/never.json)
  ascendo_cli_refuse(no_target "boosters_andoya.toml has no .target.: give orbit elements with --target"
    ${PROJECT_SOURCE_DIR}/data/cases/boosters_andoya.toml)
endif()
