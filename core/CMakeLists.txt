# yalta_core: the language, the interpreter and the control part. Standard C++ only:
# no Qt here, ever (DESIGN.md §1; CI checks it).
add_library(yalta_core STATIC
    util/files.cpp
    respond/plan_responder.cpp
    util/located_error.cpp
    util/large_stack.cpp
    lang/analysis.cpp
    lang/checker.cpp
    lang/declarations.cpp
    lang/diagnostic.cpp
    lang/expr.cpp
    lang/lexer.cpp
    lang/parser.cpp
    lang/plan_node.cpp
    lang/printer.cpp
    lang/sync_graph.cpp
    lang/term_checker.cpp
    lang/expr_checker.cpp
    lang/expr_parser.cpp
    lang/term_parser.cpp
    lang/token_cursor.cpp
    lang/text_writer.cpp
    control/action_classes.cpp
    control/backup_program.cpp
    control/controller.cpp
    control/controller_backups.cpp
    control/controller_checkpoint.cpp
    control/controller_edit.cpp
    control/embedded_run.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/default_world.cpp
    control/environment_script.cpp
    control/run_input_files.cpp
    control/json_signal.cpp
    control/json_text.cpp
    control/scripted_environment.cpp
    control/scripted_run.cpp
    control/trace_replay.cpp
    control/trace_writer.cpp
    control/world_checkpoint.cpp
    exec/act_checkpoint.cpp
    exec/act_runner.cpp
    exec/checkpoint_in.cpp
    exec/checkpoint_machine.cpp
    exec/checkpoint_out.cpp
    exec/choice_checkpoint.cpp
    exec/choice_runners.cpp
    exec/evaluator.cpp
    exec/flow_runners.cpp
    exec/graph_runtime.cpp
    exec/interpreter.cpp
    exec/node_status.cpp
    exec/plan_diff.cpp
    exec/plan_edit.cpp
    exec/sexpr_codec.cpp
    exec/signal.cpp
    exec/value.cpp
    kb/action_scope.cpp
    kb/change.cpp
    kb/control_request.cpp
    kb/effect_applier.cpp
    kb/inference_engine.cpp
    kb/recording_source.cpp
    kb/fact.cpp
    kb/fault_spec.cpp
    kb/json_value.cpp
    kb/knowledge_base.cpp
    kb/value_text.cpp
    kb/world_file_reader.cpp
    kb/world_file_writer.cpp
    world/primitive_call.cpp
    world/world.cpp
    world/world_primitives.cpp
    world/world_state.cpp
    world/world_sensors.cpp
    sim/alternative_branches.cpp
    sim/chart_rows.cpp
    sim/decision_log.cpp
    sim/duration_mode.cpp
    sim/explorer.cpp
    sim/simulation_csv.cpp
    sim/simulation_json.cpp
    sim/simulation_result.cpp
    sim/simulation_run.cpp
    sim/simulator.cpp
    sim/svg_chart.cpp
    sim/timeline.cpp
)
add_library(yalta::core ALIAS yalta_core)
target_include_directories(yalta_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(yalta_core PUBLIC YALTA_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(yalta_core
    PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
    PRIVATE yalta::warnings)

# The embedded world (cli.md §1) is compiled in: `yalta run PLAN` needs no file beside it.
file(READ ${PROJECT_SOURCE_DIR}/resources/default.world.json YALTA_DEFAULT_WORLD)
configure_file(control/default_world.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_world.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/resources/default.world.json)
