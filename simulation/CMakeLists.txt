# yalta_simulation: the studio's Simulation view (gui.md §4). It runs core/sim on a copy
# of the document's plan in a worker thread and draws the result as an interactive chart
# whose action bars select their nodes in the editor's diagram. Sources include it as
# "simulation/...".
add_library(yalta_simulation STATIC
    action_node.cpp
    action_node.h
    chart_bar_item.cpp
    chart_bar_item.h
    chart_failure_item.cpp
    chart_failure_item.h
    chart_scene.cpp
    chart_scene.h
    chart_view.cpp
    chart_view.h
    simulation_dock.cpp
    simulation_dock.h
    simulation_job.cpp
    simulation_job.h
    simulation_request.cpp
    simulation_request.h
    witness_lines.cpp
    witness_lines.h
)
add_library(yalta::simulation ALIAS yalta_simulation)
yalta_part_headers(yalta_simulation ${CMAKE_CURRENT_SOURCE_DIR} simulation)
target_link_libraries(yalta_simulation
    PUBLIC yalta::control yalta::sim yalta::editor Qt6::Widgets Qt6::Svg
    PRIVATE yalta::warnings)
