if(NOT TARGET ulel_database)
  return()
endif()
find_package(SQLite3 REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
ulel_add_test_suite(database_tests LABEL unit LIBS ulel::database SQLite::SQLite3 PkgConfig::SODIUM)

# A real recorder process the kill -9 test starts and SIGKILLs.
add_executable(kill_recorder_helper kill_recorder_helper.cpp)
target_link_libraries(kill_recorder_helper PRIVATE ulel::database ulel::project_options)
add_dependencies(database_tests kill_recorder_helper)
target_compile_definitions(database_tests PRIVATE ULEL_KILL_RECORDER_HELPER="$<TARGET_FILE:kill_recorder_helper>")
