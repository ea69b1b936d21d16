# Integration tests: run the real `ulel` executable as a user would and the app library's
# SessionService in-process (app_tests); unit tests of the app libraries themselves (app_unit_tests: the
# access_control tests and the include rules of the app's layers, no process started).
find_package(SQLite3 REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core)
set(app_unit_test_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/access_control_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/architecture_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/account_service_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/audit_service_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/device_approval_service_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/patient_service_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report_service_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/storage_service_test.cpp)
file(GLOB app_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM app_test_sources ${app_unit_test_sources})

ulel_add_test_suite(app_tests LABEL integration SOURCES ${app_test_sources}
                    LIBS ulel::cli ulel::services ulel::core ulel::hardware ulel::database SQLite::SQLite3 nlohmann_json::nlohmann_json Qt6::Core)
target_compile_definitions(app_tests PRIVATE ULEL_EXECUTABLE="$<TARGET_FILE:ulel>"
                                             ULEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             ULEL_TRANSLATIONS_DIR="${CMAKE_SOURCE_DIR}/translations"
                                             ULEL_QM_DIR="$<TARGET_PROPERTY:ulel,ULEL_QM_DIR>")
target_sources(app_tests PRIVATE run_ulel.cpp)
add_dependencies(app_tests ulel)

ulel_add_test_suite(app_unit_tests LABEL unit SOURCES ${app_unit_test_sources} LIBS ulel::services)
# architecture_test.cpp reads the sources of app/.
target_compile_definitions(app_unit_tests PRIVATE ULEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
