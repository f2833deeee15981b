ascendo_test(test_opt_collocation SOURCES opt/test_collocation.cpp LIBS ascendo::opt)
# The compressed Hermite–Simpson program against finite differences and the separated form.
ascendo_test(test_opt_condensed SOURCES opt/test_condensed.cpp LIBS ascendo::opt)
ascendo_test(test_opt_ascent SOURCES opt/test_ascent.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_from_simulation SOURCES opt/test_from_simulation.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_restart_program SOURCES opt/test_restart_program.cpp LIBS ascendo::opt ascendo::io)
# Guesses without luck: the interpolated flight, and the gravity turn that falls back giving way to it.
ascendo_test(test_opt_guess SOURCES opt/test_guess.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_orbit_target SOURCES opt/test_orbit_target.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_boosters SOURCES opt/test_boosters_orbit.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_hermite_simpson SOURCES opt/test_hermite_simpson.cpp LIBS ascendo::opt)
ascendo_test(test_opt_verify SOURCES opt/test_verify.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_target_validation SOURCES opt/test_target_validation.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_fit_key SOURCES opt/test_fit_key.cpp LIBS ascendo::opt ascendo::io)
# One force model: collocation dynamics against the simulator's right-hand side.
ascendo_test(test_opt_ascent_dynamics SOURCES opt/test_ascent_dynamics.cpp LIBS ascendo::opt ascendo::io)
# The worked example of docs/architecture.md: a user's constraint through OptimizeRequest::extend.
ascendo_test(test_opt_architecture_example SOURCES opt/test_architecture_example.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_optimize SOURCES opt/test_optimize.cpp LIBS ascendo::opt ascendo::io)
# The optimiser on the WGS 84 ellipsoid (geodetic altitude in the collocation): include/ascendo/opt/optimize.hpp
ascendo_test(test_opt_optimize_wgs84 SOURCES opt/test_optimize_wgs84.cpp LIBS ascendo::opt ascendo::io PkgConfig::GEOGRAPHICLIB)
# The optimiser's pitch_program.csv re-flown as a steering table (paper, boosters).
ascendo_test(test_opt_pitch_table_reflight SOURCES opt/test_pitch_table_reflight.cpp LIBS ascendo::opt ascendo::io)
# The wind in both consumers: collocation dynamics against flight_rate, and an optimised
# ascent through a wind against its re-flight.
ascendo_test(test_opt_wind_dynamics SOURCES opt/test_wind_dynamics.cpp LIBS ascendo::opt ascendo::io)
# Path limits: the warnings' thresholds, the alpha bound in every stage or the first N, the
# turn-rate limit, each measured from the solution's states and controls.
ascendo_test(test_opt_path_limits SOURCES opt/test_path_limits.cpp LIBS ascendo::opt ascendo::io)
# Non-uniform meshes, the segment error estimate, --mesh-tol refinement and guesses read back from --csv.
ascendo_test(test_opt_mesh SOURCES opt/test_mesh.cpp LIBS ascendo::opt ascendo::io)
# The throttle as a control: the throttled dynamics' Jacobian against finite differences and
# its thrust against the simulator's force model; bounds pinned at a constant schedule
# reproduce the fixed-schedule solution.
ascendo_test(test_opt_throttled_dynamics SOURCES opt/test_throttled_dynamics.cpp LIBS ascendo::opt ascendo::io)
ascendo_test(test_opt_throttle_optimize SOURCES opt/test_throttle_optimize.cpp LIBS ascendo::opt ascendo::io)
# Primal-dual warm starts (opt/solver.hpp) and payload maps over circular orbits (opt/payload_map.hpp).
ascendo_test(test_opt_payload_map SOURCES opt/test_payload_map.cpp LIBS ascendo::opt ascendo::io)
# The turn-rate limit judged on the CVODE re-flight: constructed samples, and the paper's
# rate-limited injection against its collocation controls.
ascendo_test(test_opt_reflight_turn_rate SOURCES opt/test_reflight_turn_rate.cpp LIBS ascendo::opt ascendo::io)
# Altitude- and pressure-triggered jettisons: the program's free boundary on the trigger,
# the re-flight dropping the mass by its own trigger (data/cases/liquid_kourou.toml variants).
ascendo_test(test_opt_event_jettison SOURCES opt/test_event_jettison.cpp LIBS ascendo::opt ascendo::io)
# Legendre–Gauss–Radau collocation: the rule, derivatives, quadrature, convergence.
ascendo_test(test_opt_radau SOURCES opt/test_radau.cpp LIBS ascendo::opt)
# The allocator setting that keeps MUMPS's freed workspace mapped between factorisations.
ascendo_test(test_opt_solver_memory SOURCES opt/test_solver_memory.cpp LIBS ascendo::opt)
