target_sources(ulel_core PRIVATE
  aitsmc.cpp
  pd_gravity.cpp
  thesis_e2.cpp)
