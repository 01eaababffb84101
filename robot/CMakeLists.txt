# yalta_robot: real robots behind the controller's robot seam (control/robot.h), through
# rosbridge v2 (JSON over WebSocket). Outside the core, which stays Qt-free: it links
# Qt WebSockets and the core, and the CLI links it when Qt is there (docs/decisions.md).
add_library(yalta_robot STATIC
    bridge_file.cpp
    goal_builder.cpp
    topic_field.cpp
    rosbridge_client.cpp
    robot_link.cpp
    robot_sensors.cpp
    robot_driver.cpp
    alarm_publisher.cpp
    robot_run.cpp
)
add_library(yalta::robot ALIAS yalta_robot)
yalta_part_headers(yalta_robot ${CMAKE_CURRENT_SOURCE_DIR} robot)
target_link_libraries(yalta_robot
    PUBLIC yalta::control Qt6::Core Qt6::WebSockets
    PRIVATE yalta::warnings)
set_target_properties(yalta_robot PROPERTIES AUTOMOC ON)
