# The Qt-free core: one static library per part, each with an include folder of its own
# and links that follow the layer map (docs/architecture.md; .ci/run checks every include
# against it). Standard C++ only: no Qt here, ever (DESIGN.md §1; CI checks it).
find_package(Threads REQUIRED)

yalta_core_part(util
    SOURCES util/allocator_policy.cpp util/files.cpp util/large_stack.cpp util/located_error.cpp
    PRIVATE Threads::Threads)

yalta_core_part(lang
    SOURCES
        lang/action_classes.cpp
        lang/analysis.cpp
        lang/checker.cpp
        lang/declarations.cpp
        lang/diagnostic.cpp
        lang/expr.cpp
        lang/expr_checker.cpp
        lang/expr_parser.cpp
        lang/gathered_nodes.cpp
        lang/lexer.cpp
        lang/parser.cpp
        lang/plan_node.cpp
        lang/printer.cpp
        lang/sync_graph.cpp
        lang/term_checker.cpp
        lang/term_parser.cpp
        lang/text_writer.cpp
        lang/token_cursor.cpp)

yalta_core_part(expr
    SOURCES expr/evaluator.cpp expr/value.cpp
    PUBLIC yalta::lang yalta::util)

yalta_core_part(exec
    SOURCES
        exec/act_checkpoint.cpp
        exec/act_runner.cpp
        exec/block_pool.cpp
        exec/action_table.cpp
        exec/checkpoint_in.cpp
        exec/checkpoint_machine.cpp
        exec/checkpoint_out.cpp
        exec/choice_checkpoint.cpp
        exec/choice_runners.cpp
        exec/flow_runners.cpp
        exec/graph_runtime.cpp
        exec/interpreter.cpp
        exec/node_status.cpp
        exec/plan_diff.cpp
        exec/plan_edit.cpp
        exec/sexpr_codec.cpp
        exec/signal.cpp
        exec/status_table.cpp
    PUBLIC yalta::expr yalta::lang yalta::util)

yalta_core_part(kb
    SOURCES
        kb/action_scope.cpp
        kb/change.cpp
        kb/control_request.cpp
        kb/effect_applier.cpp
        kb/fact.cpp
        kb/fault_spec.cpp
        kb/inference_engine.cpp
        kb/json_value.cpp
        kb/knowledge_base.cpp
        kb/recording_source.cpp
        kb/value_text.cpp
        kb/world_file_reader.cpp
        kb/world_file_writer.cpp
    PUBLIC yalta::expr yalta::lang yalta::util nlohmann_json::nlohmann_json)

yalta_core_part(world
    SOURCES
        world/primitive_call.cpp
        world/world.cpp
        world/world_primitives.cpp
        world/world_sensors.cpp
        world/world_state.cpp
    PUBLIC yalta::kb yalta::expr yalta::lang yalta::util Eigen3::Eigen
           nlohmann_json::nlohmann_json)

yalta_core_part(respond
    SOURCES respond/plan_responder.cpp
    PUBLIC yalta::exec yalta::kb yalta::lang)

yalta_core_part(script
    SOURCES script/environment_script.cpp script/scripted_environment.cpp
    PUBLIC yalta::exec yalta::lang yalta::util)

yalta_core_part(control
    SOURCES
        control/backup_program.cpp
        control/controller.cpp
        control/controller_backups.cpp
        control/controller_checkpoint.cpp
        control/controller_edit.cpp
        ${CMAKE_CURRENT_BINARY_DIR}/default_world.cpp
        control/embedded_run.cpp
        control/json_signal.cpp
        control/json_text.cpp
        control/run_input_files.cpp
        control/scripted_run.cpp
        control/trace_replay.cpp
        control/trace_writer.cpp
        control/world_checkpoint.cpp
    PUBLIC yalta::exec yalta::kb yalta::lang yalta::respond yalta::script yalta::util
           yalta::world nlohmann_json::nlohmann_json)

yalta_core_part(sim
    SOURCES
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
    PUBLIC yalta::exec yalta::kb yalta::lang yalta::respond yalta::script yalta::util
    PRIVATE yalta::expr nlohmann_json::nlohmann_json)

# yalta::core: every part, for the programs and tests that use the whole core.
add_library(yalta_core INTERFACE)
add_library(yalta::core ALIAS yalta_core)
target_link_libraries(yalta_core INTERFACE
    yalta::util yalta::lang yalta::expr yalta::exec yalta::kb yalta::world yalta::respond
    yalta::script yalta::control yalta::sim)
target_compile_definitions(yalta_core INTERFACE YALTA_VERSION="${PROJECT_VERSION}")

# The embedded world (cli.md §1) is compiled in: `yalta run PLAN` needs no file beside it.
file(READ ${PROJECT_SOURCE_DIR}/resources/default.world.json YALTA_DEFAULT_WORLD)
configure_file(control/default_world.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_world.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/resources/default.world.json)
