# yalta_gui_tests: the editor's and yalta-studio's widgets driven with QTest under
# QT_QPA_PLATFORM=offscreen, sharing the one QApplication of gui_test_main.cpp.
add_executable(yalta_gui_tests
    gui_test_main.cpp
    plan_files.h
    plan_document_test.cpp
    text_view_test.cpp
    text_margin_test.cpp
    diagnostics_dock_test.cpp
    main_window_test.cpp
    studio_options_test.cpp
    example_plans.h
    palette_drop.h
    studio_fixture.h
    diagram_layout_test.cpp
    diagram_relayout_test.cpp
    diagram_edit_items_test.cpp
    nested_plan.h
    random_edits.h
    document_places_test.cpp
    diagram_scene_test.cpp
    plan_commands_test.cpp
    edit_actions_test.cpp
    properties_dock_test.cpp
    palette_dock_test.cpp
    document_save_test.cpp
    sync_rule_tool_test.cpp
    text_apply_test.cpp
    autosave_test.cpp
    diagnostic_badges_test.cpp
    main_window_files_test.cpp
    declaration_commands_test.cpp
    declaration_panels_test.cpp
    declaration_comments_test.cpp
    sync_declarations_test.cpp
    insertion_points_test.cpp
    move_node_command_test.cpp
    drop_controller_test.cpp
    diagram_keyboard_test.cpp
    newcomer_plan_test.cpp
    class_body_editing_test.cpp
    newcomer_from_scratch_test.cpp
    deep_nesting_test.cpp
    dark_theme_test.cpp
    default_layout_test.cpp
)
# Tests name their shared fixtures and the studio by path from the repository root.
target_include_directories(yalta_gui_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta_gui_tests PRIVATE
    yalta::studio_app yalta::editor yalta_gen Qt6::Test GTest::gtest yalta::warnings)
target_compile_definitions(yalta_gui_tests PRIVATE YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Discovery runs the binary at build time without ENVIRONMENT: the main sets offscreen
# itself when QT_QPA_PLATFORM is unset (DESIGN.md §4).
gtest_discover_tests(yalta_gui_tests
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
