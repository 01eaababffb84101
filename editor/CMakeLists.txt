# yalta_editor: Edit mode. PlanDocument owns the program read from a file and its undo
# stack; commands/ are its undoable edits; the panels (text view, diagnostics, diagram)
# listen to it. diagram/ is the box-and-arrow diagram
# (layout engine, scene, items, view) that the monitor reuses. The other panels land
# with their issues. Sources include it as "editor/...".
add_library(yalta_editor STATIC
    plan_document.cpp
    plan_document.h
    term_read_back.cpp
    term_read_back.h
    autosave.cpp
    autosave.h
    diagnostic_badge_item.cpp
    diagnostic_badge_item.h
    diagnostic_badges.cpp
    diagnostic_badges.h
    diagnostic_node.cpp
    diagnostic_node.h
    diagnostics_dock.cpp
    diagnostics_dock.h
    diagram_pane.cpp
    diagram_pane.h
    diagram_view_actions.cpp
    diagram_view_actions.h
    diagram_keyboard.cpp
    diagram_keyboard.h
    document_change.h
    drop_controller.cpp
    drop_controller.h
    edit_actions.cpp
    edit_actions.h
    list_rows.cpp
    list_rows.h
    node_search.cpp
    node_search.h
    node_search_box.cpp
    node_search_box.h
    palette_dock.cpp
    palette_dock.h
    palette_list.cpp
    palette_list.h
    plan_snippet.cpp
    properties_dock.cpp
    properties_dock.h
    plan_snippet.h
    large_stack_call.h
    recent_files.cpp
    recent_files.h
    sync_rule_tool.cpp
    sync_rule_tool.h
    text_pane.cpp
    text_pane.h
    theme_chooser.cpp
    theme_chooser.h
    text_view.cpp
    text_view.h
    line_margin.cpp
    line_margin.h
    class_body_view.cpp
    class_body_view.h
    class_field_text.cpp
    class_library_dock.cpp
    class_library_dock.h
    declaration_list_page.cpp
    declaration_list_page.h
    declarations_dock.cpp
    declarations_dock.h
    diagram_tabs.cpp
    diagram_tabs.h
    class_field_text.h
    declaration_text.cpp
    declaration_text.h
    commands/add_branch_command.cpp
    commands/add_branch_command.h
    commands/add_declaration_command.cpp
    commands/add_declaration_command.h
    commands/declaration_comments.cpp
    commands/declaration_comments.h
    commands/declaration_ref.cpp
    commands/declaration_ref.h
    commands/declaration_table.cpp
    commands/declaration_table.h
    commands/remove_declaration_command.cpp
    commands/remove_declaration_command.h
    commands/rename_declaration_command.cpp
    commands/rename_declaration_command.h
    commands/replace_declaration_command.cpp
    commands/replace_declaration_command.h
    commands/add_instance_command.cpp
    commands/add_instance_command.h
    commands/add_sync_rule_command.cpp
    commands/add_sync_rule_command.h
    commands/delete_node_command.cpp
    commands/delete_node_command.h
    commands/insert_at_command.cpp
    commands/insert_at_command.h
    commands/insert_nodes_command.cpp
    commands/fresh_paste.cpp
    commands/fresh_paste.h
    commands/insertion_target.h
    commands/insert_nodes_command.h
    commands/move_node_command.cpp
    commands/move_node_command.h
    commands/move_branch_command.cpp
    commands/move_branch_command.h
    commands/plan_command.cpp
    commands/plan_command.h
    commands/remove_branch_command.cpp
    commands/remove_branch_command.h
    commands/replace_text_command.cpp
    commands/replace_text_command.h
    commands/remove_sync_rule_command.cpp
    commands/remove_sync_rule_command.h
    commands/set_actual_command.cpp
    commands/set_actual_command.h
    commands/set_guard_command.cpp
    commands/set_guard_command.h
    commands/set_instance_class_command.cpp
    commands/set_instance_class_command.h
    commands/set_node_name_command.cpp
    commands/set_plan_header_command.cpp
    commands/set_plan_header_command.h
    commands/set_node_name_command.h
    commands/term_insertion.cpp
    commands/term_insertion.h
    commands/term_move.cpp
    commands/term_move.h
    commands/node_path.cpp
    commands/term_scope.cpp
    commands/term_scope.h
    commands/node_path.h
    diagram/arrow_head.cpp
    diagram/arrow_head.h
    diagram/diagram_export.cpp
    diagram/diagram_export.h
    diagram/diagram_layout.cpp
    diagram/diagram_layout.h
    diagram/diagram_scene.cpp
    diagram/diagram_scene.h
    diagram/diagram_style.cpp
    diagram/diagram_style.h
    diagram/box_navigation.cpp
    diagram/box_navigation.h
    diagram/diagram_view.cpp
    diagram/diagram_view.h
    diagram/insertion_marks_item.cpp
    diagram/insertion_marks_item.h
    diagram/insertion_points.cpp
    diagram/insertion_points.h
    diagram/layout_engine.cpp
    diagram/layout_engine.h
    diagram/layout_relayout.cpp
    diagram/minimap_widget.cpp
    diagram/minimap_widget.h
    diagram/node_item.cpp
    diagram/node_item.h
    diagram/paper_scene.cpp
    diagram/paper_scene.h
    diagram/sync_item.cpp
    diagram/sync_item.h
    diagram/text_measure.cpp
    diagram/text_measure.h
)
add_library(yalta::editor ALIAS yalta_editor)
yalta_part_headers(yalta_editor ${CMAKE_CURRENT_SOURCE_DIR} editor)
target_link_libraries(yalta_editor
    PUBLIC yalta::exec yalta::lang yalta::util Qt6::Widgets Qt6::Svg
    PRIVATE yalta::warnings)

# The diagram's class icons belong to the library, not to yalta-studio's resources, so
# that the monitor and the tests that link the editor get them too. (Qt links a static
# library's resources through an object library, so they are not dropped.)
set(diagram_icons assemble atomic composite continuous event grasp manual move release track
    wait)
list(TRANSFORM diagram_icons PREPEND "${PROJECT_SOURCE_DIR}/resources/icons/diagram/")
list(TRANSFORM diagram_icons APPEND ".svg")
qt_add_resources(yalta_editor diagram_icons
    PREFIX "/"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES ${diagram_icons})
