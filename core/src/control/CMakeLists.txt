target_sources(ulel_core PRIVATE aitsmc.cpp)
