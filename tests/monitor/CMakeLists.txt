# yalta_monitor_tests: Run mode driven with QTest under QT_QPA_PLATFORM=offscreen, in the
# real main window, sharing the GUI tests' main (one QApplication, throw-away settings).
add_executable(yalta_monitor_tests
    ${PROJECT_SOURCE_DIR}/tests/editor/gui_test_main.cpp
    run_fixture.h
    run_completion_test.cpp
    operator_controls_test.cpp
    backup_window_test.cpp
    run_checkpoint_test.cpp
    kb_view_test.cpp
    world_view_test.cpp
    teleop_grasp_test.cpp
    rule_badges_test.cpp
)
target_link_libraries(yalta_monitor_tests PRIVATE
    yalta::studio_app yalta::monitor Qt6::Test GTest::gtest yalta::warnings)
target_compile_definitions(yalta_monitor_tests PRIVATE YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Discovery runs the binary at build time without ENVIRONMENT: the main sets offscreen
# itself when QT_QPA_PLATFORM is unset (DESIGN.md §4).
gtest_discover_tests(yalta_monitor_tests
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# The wall-clock measurements of the timer-driven run (issue 6's figures: the event loop's
# longest gap at 100x and as fast as possible, one reaction's statuses on a 5,000-action
# diagram). Speed targets are measured by hand, never in CI (a loaded machine would fail
# them): run build/tests/monitor/yalta_monitor_timing_tests on a quiet machine.
add_executable(yalta_monitor_timing_tests
    ${PROJECT_SOURCE_DIR}/tests/editor/gui_test_main.cpp
    run_fixture.h
    timing_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/bench/plan_generator.cpp
)
# The benchmarks' plan generator, for the 5,000-action figure.
target_include_directories(yalta_monitor_timing_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench)
target_link_libraries(yalta_monitor_timing_tests PRIVATE
    yalta::studio_app yalta::monitor Qt6::Test GTest::gtest yalta::warnings)
target_compile_definitions(yalta_monitor_timing_tests PRIVATE
    YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
