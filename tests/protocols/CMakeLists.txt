ulel_add_test_suite(protocols_tests LABEL unit LIBS ulel::protocols nlohmann_json::nlohmann_json)
target_compile_definitions(protocols_tests PRIVATE ULEL_PROTOCOL_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/protocols/examples")
