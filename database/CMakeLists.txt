# ulel::database -> ulel::core: SQLite storage, numbered migrations, the session recorder.
find_package(SQLite3 REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
file(GLOB_RECURSE database_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ulel_database STATIC ${database_sources})
add_library(ulel::database ALIAS ulel_database)
target_include_directories(ulel_database PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ulel_database PUBLIC ulel::core PRIVATE SQLite::SQLite3 PkgConfig::SODIUM
                                           nlohmann_json::nlohmann_json ulel::project_options)
