target_sources(ulel_core PRIVATE
  pd_gravity.cpp)
