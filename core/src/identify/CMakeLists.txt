target_sources(ulel_core PRIVATE
  filtered_regressor.cpp
  identified_device.cpp
  least_squares.cpp
  online_estimator.cpp
  passive_resistance.cpp
  state_variable_filter.cpp)
