# yalta_studio_app: the desktop program minus its main(), so that the GUI tests drive the
# same MainWindow, option parser and screenshot code as yalta-studio.
add_library(yalta_studio_app STATIC
    main_window.cpp
    main_window_menus.cpp
    main_window.h
    screenshot.cpp
    screenshot.h
    studio_options.cpp
    studio_options.h
)
add_library(yalta::studio_app ALIAS yalta_studio_app)
target_include_directories(yalta_studio_app PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta_studio_app
    PUBLIC yalta::core yalta::editor yalta::monitor yalta::simulation Qt6::Widgets
    PRIVATE yalta::help yalta::warnings)

# yalta-studio: the editor and monitor. It lands in build/app/, next to yalta.
qt_add_resources(studio_resources ${PROJECT_SOURCE_DIR}/resources/studio.qrc)
add_executable(yalta-studio main.cpp ${studio_resources})
target_include_directories(yalta-studio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta-studio PRIVATE yalta::studio_app yalta::warnings)
set_target_properties(yalta-studio PROPERTIES
    OUTPUT_NAME yalta-studio
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
