ulel_add_test_suite(hardware_tests LABEL unit LIBS ulel::hardware)
# The CAN commands as separate processes on vcan0 (label vcan; skips without AF_CAN).
add_test(NAME VcanDrivesCli.SimulateThenHardwareCheck COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vcan_drives_cli_test.sh
                                                              $<TARGET_FILE:ulel>)
set_tests_properties(VcanDrivesCli.SimulateThenHardwareCheck PROPERTIES LABELS "integration;vcan" TIMEOUT 600 RESOURCE_LOCK vcan0
                                                                        SKIP_RETURN_CODE 77)
# The vcan process tests run `ulel drives simulate` (skipped when the binary is missing).
if(TARGET ulel)
  target_compile_definitions(hardware_tests PRIVATE ULEL_CLI_PATH="$<TARGET_FILE:ulel>")
endif()
target_compile_definitions(hardware_tests PRIVATE ULEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
