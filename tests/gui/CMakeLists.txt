# The GUI's tests (label gui): QTest drives the real widgets of the station under the offscreen
# platform (gui_test_main.cpp sets QT_QPA_PLATFORM=offscreen unless it is set), on scratch databases,
# with lockstep simulated sessions.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Test)
file(GLOB gui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ulel_add_test_suite(gui_tests LABEL gui OWN_MAIN SOURCES ${gui_test_sources}
                    LIBS ulel::gui ulel::services ulel::core ulel::database Qt6::Widgets Qt6::Test)
target_sources(gui_tests PRIVATE gui_test_main.cpp gui_fixture.cpp)
# GuiTest::waitFor's time limits scale like the tests' own timeouts (the dev preset: x5 under the sanitizers).
set_source_files_properties(gui_fixture.cpp PROPERTIES COMPILE_DEFINITIONS ULEL_TEST_TIMEOUT_SCALE=${ULEL_TEST_TIMEOUT_SCALE})
target_compile_definitions(gui_tests PRIVATE ULEL_EXECUTABLE="$<TARGET_FILE:ulel>"
                                             ULEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(gui_tests ulel)
# The station loads its translations from :/i18n (embedded in `ulel` by qt_add_translations);
# the GUI tests embed the same .qm files (built by the ulel target) there, so a language switch
# in a test shows the real French.
set(gui_test_qm ${CMAKE_BINARY_DIR}/app/ulel_en.qm ${CMAKE_BINARY_DIR}/app/ulel_fr.qm)
set_source_files_properties(${gui_test_qm} PROPERTIES GENERATED TRUE)
qt_add_resources(gui_tests "gui_test_translations" PREFIX "/i18n" BASE ${CMAKE_BINARY_DIR}/app FILES ${gui_test_qm})
# On a real X display (Xvfb, the xcb platform): the main window appears and nothing is written to stderr.
add_test(NAME GuiXvfb.MainWindowAppearsWithNothingOnStderr
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xvfb_main_window_test.sh $<TARGET_FILE:ulel>)
set_tests_properties(GuiXvfb.MainWindowAppearsWithNothingOnStderr PROPERTIES LABELS "gui;integration"
                                                                             TIMEOUT ${ULEL_TEST_TIMEOUT_S})
# The responsiveness tests measure the GUI thread's longest gap between 10 ms timer ticks (< 100 ms, issue
# 17): on the 2-core machine a second test beside them starves the thread of a core, so they run alone.
foreach(t IN ITEMS SessionFinishTest.AFinishDuringATenSecondStorageStallKeepsTheEventLoopAnswering
                   SessionFinishTest.ARobotThatTakesTwoSecondsToStopKeepsTheEventLoopAnsweringAndTheEmergencyStopLive
                   ShellSettingsTest.SavingTheRobotRunsOffTheGuiThreadAndShowsItsResultAfterwards)
  set_tests_properties(${t} PROPERTIES RUN_SERIAL TRUE)
endforeach()
