# yalta: the headless tool; it links the core alone. Its commands live in a library so
# that the tests can run them in-process.
add_library(yalta_cli STATIC
    cli/cli_arguments.cpp
    cli/cli_inputs.cpp
    cli/cli_commands.cpp
    cli/dot_writer.cpp
    cli/run_command.cpp
    cli/simulate_command.cpp
)
add_library(yalta::cli ALIAS yalta_cli)
target_include_directories(yalta_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(yalta_cli PUBLIC yalta::core PRIVATE yalta::warnings)

add_executable(yalta cli/main.cpp)
target_link_libraries(yalta PRIVATE yalta::cli yalta::warnings)

if(NOT YALTA_CORE_ONLY)
    add_subdirectory(studio)
endif()
