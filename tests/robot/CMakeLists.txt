# yalta_robot_tests: the rosbridge link against a rosbridge v2 test server on loopback
# (QWebSocketServer), in one binary with its own main (a QCoreApplication's event loop).
add_library(yalta_robot_test_server STATIC rosbridge_test_server.cpp)
target_include_directories(yalta_robot_test_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(yalta_robot_test_server
    PUBLIC Qt6::WebSockets nlohmann_json::nlohmann_json PRIVATE yalta::warnings)
set_target_properties(yalta_robot_test_server PROPERTIES AUTOMOC ON)

add_executable(yalta_robot_tests
    robot_test_main.cpp
    bridge_file_test.cpp
    robot_link_test.cpp
    robot_run_test.cpp
)
target_link_libraries(yalta_robot_tests PRIVATE
    yalta::robot yalta::cli yalta_robot_test_server Qt6::Test GTest::gtest yalta::warnings)
target_compile_definitions(yalta_robot_tests PRIVATE YALTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(yalta_robot_tests
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS robot)

# The same server alone, to try yalta run --robot by hand (README).
add_executable(yalta_rosbridge_test_server test_server_main.cpp)
target_link_libraries(yalta_rosbridge_test_server PRIVATE yalta_robot_test_server yalta::warnings)
