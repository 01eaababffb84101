# Generated plans (issue 13): a seeded generator of plans and scripts, and the oracles
# that check the project against itself on them. The CI part is a gtest per seed; the
# soak program (tests/soak/) runs thousands.
add_library(yalta_gen STATIC
    gen_random.h
    generated_case.h
    generated_case.cpp
    term.h
    term.cpp
    scripted_generator.cpp
    generated_script.h
    generated_script.cpp
    world_generator.cpp
    symbolic_generator.cpp
    case_runner.h
    case_runner.cpp
    trace_oracles.h
    trace_oracles.cpp
    oracles.h
    oracles.cpp
)
target_include_directories(yalta_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(yalta_gen PUBLIC yalta::core PRIVATE yalta::warnings)

# A few hundred seeds, each resumed at every step: some 10 s of CPU; under ASan+UBSan a
# seed costs about a second of CPU, so fewer there, to stay well within a minute.
if(YALTA_SANITIZE)
    set(YALTA_GEN_CI_SEEDS 30)
else()
    set(YALTA_GEN_CI_SEEDS 300)
endif()
add_executable(yalta_generated_plan_tests generated_plans_test.cpp generated_faults_test.cpp)
target_compile_definitions(yalta_generated_plan_tests PRIVATE
    YALTA_GEN_CI_SEEDS=${YALTA_GEN_CI_SEEDS})
target_link_libraries(yalta_generated_plan_tests PRIVATE yalta_gen yalta::warnings
                      GTest::gtest GTest::gtest_main)
gtest_discover_tests(yalta_generated_plan_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
