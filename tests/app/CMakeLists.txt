# Integration tests: run the real `ulel` executable as a user would.
find_package(SQLite3 REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core)
ulel_add_test_suite(app_tests LABEL integration LIBS ulel::app ulel::core ulel::hardware ulel::database SQLite::SQLite3
                                                     nlohmann_json::nlohmann_json Qt6::Core)
target_compile_definitions(app_tests PRIVATE ULEL_EXECUTABLE="$<TARGET_FILE:ulel>"
                                             ULEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             ULEL_TRANSLATIONS_DIR="${CMAKE_SOURCE_DIR}/translations"
                                             ULEL_QM_DIR="$<TARGET_PROPERTY:ulel,ULEL_QM_DIR>")
target_sources(app_tests PRIVATE run_ulel.cpp)
add_dependencies(app_tests ulel)
