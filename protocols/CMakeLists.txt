# ulel::protocols -> ulel::core: exercise prescriptions, validation, trajectories, JSON files.
file(GLOB_RECURSE protocols_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ulel_protocols STATIC ${protocols_sources})
add_library(ulel::protocols ALIAS ulel_protocols)
target_include_directories(ulel_protocols PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ulel_protocols PUBLIC ulel::core PRIVATE nlohmann_json::nlohmann_json ulel::project_options)
