# yalta_monitor_tests: Run mode driven with QTest under QT_QPA_PLATFORM=offscreen, in the
# real main window, sharing the GUI tests' main (one QApplication, throw-away settings).
add_executable(yalta_monitor_tests
    ${PROJECT_SOURCE_DIR}/tests/editor/gui_test_main.cpp
    run_fixture.h
    controller_rig.h
    run_clock_unit_test.cpp
    operator_commands_test.cpp
    teleoperation_test.cpp
    kb_edits_test.cpp
    run_completion_test.cpp
    operator_controls_test.cpp
    stop_then_redo_test.cpp
    backup_window_test.cpp
    run_checkpoint_test.cpp
    online_edit_test.cpp
    kb_view_test.cpp
    world_view_test.cpp
    teleop_grasp_test.cpp
    rule_badges_test.cpp
    replay_test.cpp
    breakpoint_test.cpp
    diagram_controls_test.cpp
    operator_desk_test.cpp
    run_clock_test.cpp
    readable_numbers_test.cpp
    robot_run_mode_test.cpp
)
# Tests name their shared fixtures and the studio by path from the repository root.
target_include_directories(yalta_monitor_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta_monitor_tests PRIVATE
    yalta::studio_app yalta::monitor yalta_robot_test_server Qt6::Test GTest::gtest
    yalta::warnings)
target_compile_definitions(yalta_monitor_tests PRIVATE YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Discovery runs the binary at build time without ENVIRONMENT: the main sets offscreen
# itself when QT_QPA_PLATFORM is unset (DESIGN.md §4).
gtest_discover_tests(yalta_monitor_tests
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
