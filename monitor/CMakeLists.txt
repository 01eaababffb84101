# yalta_monitor: Run mode. RunSession owns a run and turns the controller's observer
# callbacks into Qt signals; its parts drive it (RunClock: the QTimer) and act on it
# (OperatorCommands, Teleoperation, KbEdits); the windows and panels of Run mode (the
# statuses on the editor's diagram, composite windows, operator, alarm, trace, KB and world docks, the rules on running actions)
# listen to it. Sources include it as "monitor/...".
add_library(yalta_monitor STATIC
    alarm_dock.cpp
    alarm_dock.h
    breakpoint_dock.cpp
    breakpoint_dock.h
    breakpoint_mark_item.cpp
    breakpoint_mark_item.h
    breakpoint_marks.cpp
    breakpoint_marks.h
    breakpoint_tool.cpp
    breakpoint_tool.h
    breakpoints.cpp
    breakpoints.h
    composite_window.cpp
    composite_window.h
    composite_windows.cpp
    composite_windows.h
    kb_edits.cpp
    kb_edits.h
    kb_view.cpp
    kb_view.h
    rule_badge.cpp
    rule_badge.h
    rule_badges.cpp
    rule_badges.h
    control_button_item.cpp
    control_button_item.h
    diagram_controls.cpp
    diagram_controls.h
    online_edit.cpp
    online_edit.h
    operator_commands.cpp
    operator_commands.h
    operator_choices.cpp
    operator_choices.h
    operator_dock.cpp
    operator_dock.h
    replay_dock.cpp
    replay_dock.h
    replay_mode.cpp
    replay_mode.h
    replay_session.cpp
    replay_session.h
    run_clock.cpp
    run_clock.h
    run_mode.cpp
    run_mode.h
    resumed_ids.cpp
    resumed_ids.h
    run_node.cpp
    run_node.h
    run_session.cpp
    run_session.h
    run_tool_bar.cpp
    run_tool_bar.h
    status_feed.h
    status_overlay.cpp
    status_overlay.h
    teleop_pad.cpp
    teleop_pad.h
    teleoperation.cpp
    teleoperation.h
    trace_dock.cpp
    trace_dock.h
    world_canvas.cpp
    world_canvas.h
    world_view.cpp
    world_view.h
    value_texts.cpp
    value_texts.h
    exact_value_delegate.cpp
    exact_value_delegate.h
    robot_indicator.cpp
    robot_indicator.h
    run_environment.cpp
    run_environment.h
    run_environment_dialog.cpp
    run_environment_dialog.h
)
add_library(yalta::monitor ALIAS yalta_monitor)
yalta_part_headers(yalta_monitor ${CMAKE_CURRENT_SOURCE_DIR} monitor)
target_link_libraries(yalta_monitor
    PUBLIC yalta::control yalta::editor yalta::robot Qt6::Widgets
    PRIVATE yalta::warnings)
