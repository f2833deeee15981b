# Fuzz targets for the case-file reader (fuzz_case) and the command line (fuzz_cli).
# By default each links the seeded mutation driver and runs as bounded ctests; with
# -DASCENDO_LIBFUZZER=ON (clang, with ASCENDO_SANITIZE including fuzzer-no-link) they link
# libFuzzer instead, for the long runs of tools/fuzz/run-fuzz.sh.
option(ASCENDO_LIBFUZZER "Link the fuzz targets with libFuzzer (clang) instead of the mutation driver" OFF)
if(TARGET ascendo_cli_lib)
  set(_fuzz ${CMAKE_CURRENT_LIST_DIR})
  function(ascendo_fuzz_target name source)
    add_executable(${name} ${_fuzz}/${source} ${_fuzz}/outcome.cpp)
    if(ASCENDO_LIBFUZZER)
      target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    else()
      target_sources(${name} PRIVATE ${_fuzz}/mutation_driver.cpp)
    endif()
    target_link_libraries(${name} PRIVATE ${ARGN})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE ASCENDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(${name} PRIVATE ${ASCENDO_WARNING_FLAGS})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  endfunction()
  ascendo_fuzz_target(fuzz_case case_target.cpp ascendo::io)
  ascendo_fuzz_target(fuzz_cli cli_target.cpp ascendo_cli_lib)

  if(NOT ASCENDO_LIBFUZZER)
    set(_work ${PROJECT_BINARY_DIR}/fuzz-work)
    file(MAKE_DIRECTORY ${_work})
    # Budget of each mutation run: the first ASCENDO_FUZZ_RUNS inputs of the seeded sequence,
    # or ASCENDO_FUZZ_SECONDS, whichever comes first.
    set(ASCENDO_FUZZ_RUNS 1000000 CACHE STRING "Inputs per ctest mutation-fuzz run")
    set(ASCENDO_FUZZ_SECONDS 20 CACHE STRING "Seconds per ctest mutation-fuzz run")
    foreach(t case cli)
      # Every committed seed and every recorded reproducer, once: handled without a finding.
      add_test(NAME fuzz_${t}_replay
        COMMAND fuzz_${t} --replay --timeout 30 --findings ${PROJECT_BINARY_DIR}/fuzz-findings/replay
          ${_fuzz}/corpus/${t} ${_fuzz}/crashes/${t}
        WORKING_DIRECTORY ${_work})
      add_test(NAME fuzz_${t}_mutation
        COMMAND fuzz_${t} --seed 1 --runs ${ASCENDO_FUZZ_RUNS} --seconds ${ASCENDO_FUZZ_SECONDS}
          --timeout 10 --dict ${_fuzz}/${t}.dict --findings ${PROJECT_BINARY_DIR}/fuzz-findings
          ${_fuzz}/corpus/${t}
        WORKING_DIRECTORY ${_work})
      set_tests_properties(fuzz_${t}_replay fuzz_${t}_mutation PROPERTIES LABELS fuzz)
    endforeach()
  endif()
endif()
