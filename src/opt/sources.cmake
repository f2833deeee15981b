# ascendo::opt: direct collocation (Hermite–Simpson) solved with Ipopt. Ipopt stays
# private: the public headers (include/ascendo/opt/) hold no solver type.
ascendo_library(ascendo_opt opt
  SOURCES
    ${PROJECT_SOURCE_DIR}/src/opt/problem.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/radau.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/condensed.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/nlp.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/trajectory.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/mesh.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/ipopt_solver.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/ascent_program.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/from_simulation.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/optimiser_models.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/optimize.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/payload_map.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/orbit_target.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/path_limits.cpp
    ${PROJECT_SOURCE_DIR}/src/opt/verify.cpp
  PUBLIC ascendo::sim ascendo::fit_models
  PRIVATE PkgConfig::IPOPT)
target_link_libraries(ascendo_all INTERFACE ascendo::opt)
