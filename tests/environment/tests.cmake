# Atmosphere models: include/ascendo/environment/{atmosphere,ardc1959,us1976,
# exponential_atmosphere,geopotential}.hpp
ascendo_test(test_environment_atmosphere SOURCES environment/test_atmosphere.cpp
  LABELS atmosphere)
ascendo_test(test_environment_atmosphere_jet SOURCES environment/test_atmosphere_jet.cpp
  LIBS Ceres::ceres LABELS atmosphere)
# Smooth atmosphere from splines of known value: include/ascendo/environment/smooth_atmosphere.hpp
ascendo_test(test_environment_smooth_atmosphere SOURCES environment/test_smooth_atmosphere.cpp
  LABELS atmosphere)
# The wind profile: include/ascendo/environment/wind.hpp
ascendo_test(test_environment_wind SOURCES environment/test_wind.cpp)
