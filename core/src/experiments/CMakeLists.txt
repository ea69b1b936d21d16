target_sources(ulel_core PRIVATE
  excitation_trajectories.cpp
  identification.cpp
  thesis_e1.cpp)
