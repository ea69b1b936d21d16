# Spasm protection end to end in lockstep (the app's session wiring, no process).
ulel_add_test_suite(spasm_tests LABEL integration LIBS ulel::services)
target_compile_definitions(spasm_tests PRIVATE ULEL_PROTOCOL_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/protocols/examples")
