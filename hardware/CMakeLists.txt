# ulel::hardware -> ulel::core: robot backends (simulated robot; SocketCAN + CANopen CiA 402).
file(GLOB_RECURSE hardware_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ulel_hardware STATIC ${hardware_sources})
add_library(ulel::hardware ALIAS ulel_hardware)
target_include_directories(ulel_hardware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# libsocketcan (Debian: libsocketcan-dev): restarts a bus-off CAN controller over netlink.
pkg_check_modules(SOCKETCAN REQUIRED IMPORTED_TARGET GLOBAL libsocketcan)
target_link_libraries(ulel_hardware PUBLIC ulel::core PRIVATE nlohmann_json::nlohmann_json PkgConfig::SOCKETCAN
                                                               ulel::project_options)
