# yalta_monitor: Run mode (RunSession driving the controller, the monitor's windows and
# panels). It lands with its issue, on top of the controller; until then it is an
# interface library, so that yalta-studio already links the target it will use.
add_library(yalta_monitor INTERFACE)
add_library(yalta::monitor ALIAS yalta_monitor)
target_link_libraries(yalta_monitor INTERFACE yalta::editor)
