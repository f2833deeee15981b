# Optimiser benchmark: the paper's ascent at the default mesh, exact Hessian vs L-BFGS.
ascendo_benchmark(bench_opt SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_opt.cpp LIBS ascendo::opt ascendo::io)
target_include_directories(bench_opt PRIVATE ${PROJECT_SOURCE_DIR}/tests/opt)
