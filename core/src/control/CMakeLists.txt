target_sources(ulel_core PRIVATE
  adaptive_controller.cpp)
