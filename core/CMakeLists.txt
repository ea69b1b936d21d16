# ulel::core — model, controllers, observers, estimators, simulated plant,
# metrics, session engine and the interfaces backends and recorders implement.
# Eigen only: no Qt, no SQLite, no OS I/O.
add_library(ulel_core STATIC)
add_library(ulel::core ALIAS ulel_core)
target_include_directories(ulel_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ulel_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE ulel::project_options)
if(ULEL_CHECK_RT_MALLOC)
  # Lets tests wrap RT paths in Eigen::internal::set_is_malloc_allowed(false).
  target_compile_definitions(ulel_core PUBLIC EIGEN_RUNTIME_NO_MALLOC)
endif()

# Each area lists its own sources in src/<area>/CMakeLists.txt.
foreach(area model trajectory sim control observe identify metrics session experiments)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/CMakeLists.txt)
    add_subdirectory(src/${area})
  endif()
endforeach()
