ulel_add_test_suite(hardware_tests LABEL unit LIBS ulel::hardware)
# The CAN commands as separate processes on vcan0 (label vcan; skips without AF_CAN).
add_test(NAME VcanDrivesCli.SimulateThenHardwareCheck COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vcan_drives_cli_test.sh
                                                              $<TARGET_FILE:ulel>)
set_tests_properties(VcanDrivesCli.SimulateThenHardwareCheck PROPERTIES LABELS "integration;vcan" TIMEOUT 600 RESOURCE_LOCK vcan0
                                                                        SKIP_RETURN_CODE 77)
# A whole session over CAN between `ulel drives simulate --sync-clock` and `ulel session run --backend canopen`: it
# completes and is stored, and a drive fault injected on the drives' clock ends the next one faulted, stored with
# its code (vcan_session_cli_test.sh; about 70 s inside vcan-vm).
add_test(NAME VcanSessionCli.AWholeSessionAndAnInjectedDriveFaultOverCan
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vcan_session_cli_test.sh $<TARGET_FILE:ulel>)
set_tests_properties(VcanSessionCli.AWholeSessionAndAnInjectedDriveFaultOverCan
                     PROPERTIES LABELS "integration;vcan" TIMEOUT 900 RESOURCE_LOCK vcan0 SKIP_RETURN_CODE 77)
# The vcan process tests run `ulel drives simulate` (skipped when the binary is missing).
if(TARGET ulel)
  target_compile_definitions(hardware_tests PRIVATE ULEL_CLI_PATH="$<TARGET_FILE:ulel>")
endif()
target_compile_definitions(hardware_tests PRIVATE ULEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
