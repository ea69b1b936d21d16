target_sources(ulel_core PRIVATE
  excitation_trajectories.cpp
  identification.cpp)
