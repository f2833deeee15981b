# Stage sizing: include/ascendo/vehicle/staging.hpp
ascendo_test(test_vehicle_staging SOURCES vehicle/test_staging.cpp)
# Aerodynamics (Cd tables, AeroModel): include/ascendo/vehicle/aero.hpp
ascendo_test(test_vehicle_aero SOURCES vehicle/test_aero.cpp fit/allocation_counter.cpp LIBS Ceres::ceres)
ascendo_test(test_vehicle_liftoff SOURCES vehicle/test_liftoff.cpp)
# PCHIP node slopes on unequal intervals, worked by hand: include/ascendo/vehicle/aero.hpp
ascendo_test(test_vehicle_pchip SOURCES vehicle/test_pchip_slopes.cpp)
# Smooth Cd(Mach): flat, C2 ends and refusals: include/ascendo/vehicle/smooth_cd.hpp
ascendo_test(test_vehicle_smooth_cd SOURCES vehicle/test_smooth_cd.cpp)
# Liquid engines: nozzle thrust, throttle schedules, engine input: include/ascendo/vehicle/engine.hpp
ascendo_test(test_vehicle_engine SOURCES vehicle/test_engine.cpp LIBS ascendo::io ascendo::sim)
