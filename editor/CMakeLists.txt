# yalta_editor: Edit mode. PlanDocument owns the program read from a file; the panels
# (text view, diagnostics) listen to it. The diagram, the undo commands and the other
# panels land with their issues. Sources include it as "editor/...".
add_library(yalta_editor STATIC
    plan_document.cpp
    plan_document.h
    diagnostics_dock.cpp
    diagnostics_dock.h
    text_view.cpp
    text_view.h
)
add_library(yalta::editor ALIAS yalta_editor)
target_include_directories(yalta_editor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta_editor
    PUBLIC yalta::core Qt6::Widgets Qt6::Svg
    PRIVATE yalta::warnings)
