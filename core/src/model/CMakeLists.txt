target_sources(ulel_core PRIVATE
  device_config.cpp
  dynamics.cpp
  generated_dynamics.cpp
  kinematics.cpp
  standard_parameters.cpp)
