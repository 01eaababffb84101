# yalta_simulation_tests: the studio's Simulation view driven with QTest under
# QT_QPA_PLATFORM=offscreen, in the real main window, sharing the GUI tests' main.
add_executable(yalta_simulation_tests
    ${PROJECT_SOURCE_DIR}/tests/editor/gui_test_main.cpp
    simulation_fixture.h
    simulation_view_test.cpp
    chart_export_test.cpp
    chart_theme_test.cpp
)
# Tests name their shared fixtures and the studio by path from the repository root.
target_include_directories(yalta_simulation_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta_simulation_tests PRIVATE
    yalta::studio_app yalta::simulation Qt6::Test GTest::gtest yalta::warnings)
target_compile_definitions(yalta_simulation_tests PRIVATE YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Discovery runs the binary at build time without ENVIRONMENT: the main sets offscreen
# itself when QT_QPA_PLATFORM is unset (DESIGN.md §4).
gtest_discover_tests(yalta_simulation_tests
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# A picture of the view for people (not a test): yalta_simulation_screenshot PLAN OUT.png.
add_executable(yalta_simulation_screenshot simulation_screenshot.cpp)
target_include_directories(yalta_simulation_screenshot PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta_simulation_screenshot PRIVATE
    yalta::studio_app yalta::simulation Qt6::Test yalta::warnings)
