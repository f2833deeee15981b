# Smooth-model fits (include/ascendo/fit/): Ceres spline fitter,
# Cd(Mach) and atmosphere fits, their JSON files.
ascendo_test(test_fit_spline_fit SOURCES fit/test_spline_fit.cpp LIBS ascendo::fit)
ascendo_test(test_fit_cd SOURCES fit/test_cd_fit.cpp LIBS ascendo::fit Ceres::ceres)
ascendo_test(test_fit_atmosphere SOURCES fit/test_atmosphere_fit.cpp fit/allocation_counter.cpp LIBS ascendo::fit Ceres::ceres)

# `ascendo fit`: deterministic output files; bad tables rejected with exit status 2.
if(TARGET ascendo_cli)
  foreach(mode twice bad_table)
    add_test(NAME cli_fit_${mode}
      COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:ascendo_cli> -DSRC=${PROJECT_SOURCE_DIR}
        -DWORK=${PROJECT_BINARY_DIR}/cli-fit-${mode} -DMODE=${mode}
        -P ${CMAKE_CURRENT_LIST_DIR}/cli_fit.cmake)
  endforeach()
endif()
ascendo_test(test_fit_allocation_counter SOURCES fit/test_allocation_counter.cpp fit/allocation_counter.cpp)
