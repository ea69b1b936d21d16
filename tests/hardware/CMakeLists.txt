ulel_add_test_suite(hardware_tests LABEL unit LIBS ulel::hardware)
