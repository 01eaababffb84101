# Benchmarks (Google Benchmark), run by hand; figures go into the issue notes:
#   build/tests/bench/yalta_bench_language
add_executable(yalta_bench_language bench_language.cpp bench_main.cpp plan_generator.cpp)
target_link_libraries(yalta_bench_language PRIVATE yalta::core yalta::warnings
                      benchmark::benchmark)

add_executable(yalta_bench_interpreter bench_interpreter.cpp bench_main.cpp counting_allocator.cpp)
target_link_libraries(yalta_bench_interpreter PRIVATE yalta::core yalta::warnings
                      benchmark::benchmark)

add_executable(yalta_bench_control bench_control.cpp bench_main.cpp)
target_link_libraries(yalta_bench_control PRIVATE yalta::core yalta::warnings
                      benchmark::benchmark)
target_compile_definitions(yalta_bench_control PRIVATE YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(NOT YALTA_CORE_ONLY)
    # Its own main: the diagram needs a QApplication (offscreen unless told otherwise).
    add_executable(yalta_bench_editor bench_editor.cpp plan_generator.cpp)
    target_link_libraries(yalta_bench_editor PRIVATE yalta::editor yalta::warnings
                          benchmark::benchmark)

    # Run mode in the real main window (issue 6's figures): its own main, as above.
    add_executable(yalta_bench_monitor bench_monitor.cpp plan_generator.cpp)
    target_include_directories(yalta_bench_monitor PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(yalta_bench_monitor PRIVATE yalta::studio_app yalta::monitor Qt6::Test
                          yalta::warnings benchmark::benchmark)
    target_compile_definitions(yalta_bench_monitor PRIVATE
                               YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

    # Issue 15's editing targets in the real main window: its own main, as above.
    add_executable(yalta_bench_studio bench_studio_edits.cpp plan_generator.cpp)
    target_include_directories(yalta_bench_studio PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(yalta_bench_studio PRIVATE yalta::studio_app Qt6::Test yalta::warnings
                          benchmark::benchmark)
endif()

add_executable(yalta_bench_simulate bench_simulate.cpp bench_main.cpp)
target_link_libraries(yalta_bench_simulate PRIVATE yalta::core yalta::warnings
                      benchmark::benchmark)

if(NOT YALTA_CORE_ONLY)
    # The robot link's round trips on loopback (issue 16): its own main (a QCoreApplication).
    add_executable(yalta_bench_robot bench_robot.cpp)
    target_link_libraries(yalta_bench_robot PRIVATE yalta::robot yalta_robot_test_server
                          yalta::warnings benchmark::benchmark)
endif()
