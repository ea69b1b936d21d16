pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)
ulel_add_test_suite(core_tests LABEL unit LIBS ulel::core PkgConfig::KDL)
