target_sources(ulel_core PRIVATE quintic.cpp thesis_trajectories.cpp)
