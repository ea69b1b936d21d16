target_sources(ulel_core PRIVATE
  adaptive_controller.cpp
  aitsmc.cpp
  pd_gravity.cpp
  thesis_e2.cpp)
