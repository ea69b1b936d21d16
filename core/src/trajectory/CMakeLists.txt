target_sources(ulel_core PRIVATE thesis_trajectories.cpp)
