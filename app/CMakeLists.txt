# yalta_help: what yalta and yalta-studio say about themselves, the one source of their
# --help, man pages and bash completions; yalta_help_tool writes the latter two at build time.
add_library(yalta_help STATIC
    help/program_help.cpp
    help/help_text.cpp
    help/man_page.cpp
    help/bash_completion.cpp
)
add_library(yalta::help ALIAS yalta_help)
yalta_part_headers(yalta_help ${CMAKE_CURRENT_SOURCE_DIR}/help help)
target_link_libraries(yalta_help PRIVATE yalta::warnings)
add_executable(yalta_help_tool help/help_tool.cpp)
target_link_libraries(yalta_help_tool PRIVATE yalta::help yalta::warnings)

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
yalta_part_headers(yalta_cli ${CMAKE_CURRENT_SOURCE_DIR}/cli cli)
target_link_libraries(yalta_cli PUBLIC yalta::core yalta::help PRIVATE yalta::warnings)
# --robot needs Qt WebSockets: a core-only build has no robot link, and says so (exit 2).
if(TARGET yalta::robot)
    target_link_libraries(yalta_cli PUBLIC yalta::robot)
    target_compile_definitions(yalta_cli PRIVATE YALTA_WITH_ROBOT=1)
endif()

add_executable(yalta cli/main.cpp)
target_link_libraries(yalta PRIVATE yalta::cli yalta::warnings)

if(NOT YALTA_CORE_ONLY)
    add_subdirectory(studio)
endif()
