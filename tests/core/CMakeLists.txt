add_executable(yalta_core_tests
    test_support.cpp
    layer_map_test.cpp
    observer_subscription_test.cpp
    lexer_test.cpp
    parser_test.cpp
    printer_test.cpp
    checker_test.cpp
    sync_graph_test.cpp
    golden_diagnostics_test.cpp
    cli_test.cpp
    help_test.cpp
    run_input_files_test.cpp
    fuzz_corpus_test.cpp
    interpreter_rules_test.cpp
    run_form_test.cpp
    interpreter_third_pass_test.cpp
    checkpoint_test.cpp
    backup_plan_test.cpp
    controller_test.cpp
    golden_trace_test.cpp
    scripted_run_test.cpp
    plan_diff_test.cpp
    plan_edit_test.cpp
    plan_responder_test.cpp
    kb_test.cpp
    world_checkpoint_test.cpp
    world_file_test.cpp
    inference_test.cpp
    world_test.cpp
    kb_world_test.cpp
    simulate_test.cpp
    alternative_plans.h
    value_text_test.cpp
    trace_replay_test.cpp
)
target_link_libraries(yalta_core_tests PRIVATE yalta::core yalta::cli yalta::warnings
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(yalta_core_tests PRIVATE
    YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(yalta_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
