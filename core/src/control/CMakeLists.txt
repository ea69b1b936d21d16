target_sources(ulel_core PRIVATE aitsmc.cpp thesis_e2.cpp)
