target_sources(ulel_core PRIVATE
  online_estimator.cpp
  state_variable_filter.cpp)
