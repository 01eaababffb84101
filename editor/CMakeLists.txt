# yalta_editor: Edit mode. PlanDocument owns the program read from a file; the panels
# (text view, diagnostics, diagram) listen to it. diagram/ is the box-and-arrow diagram
# (layout engine, scene, items, view) that the monitor reuses. The undo commands and the
# other panels land with their issues. Sources include it as "editor/...".
add_library(yalta_editor STATIC
    plan_document.cpp
    plan_document.h
    diagnostics_dock.cpp
    diagnostics_dock.h
    diagram_pane.cpp
    diagram_pane.h
    text_view.cpp
    text_view.h
    diagram/arrow_head.cpp
    diagram/arrow_head.h
    diagram/diagram_export.cpp
    diagram/diagram_export.h
    diagram/diagram_layout.cpp
    diagram/diagram_layout.h
    diagram/diagram_scene.cpp
    diagram/diagram_scene.h
    diagram/diagram_style.cpp
    diagram/diagram_style.h
    diagram/diagram_view.cpp
    diagram/diagram_view.h
    diagram/layout_engine.cpp
    diagram/layout_engine.h
    diagram/node_item.cpp
    diagram/node_item.h
    diagram/sync_item.cpp
    diagram/sync_item.h
    diagram/text_measure.cpp
    diagram/text_measure.h
)
add_library(yalta::editor ALIAS yalta_editor)
target_include_directories(yalta_editor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(yalta_editor
    PUBLIC yalta::core Qt6::Widgets Qt6::Svg
    PRIVATE yalta::warnings)

# The diagram's class icons belong to the library, not to yalta-studio's resources, so
# that the monitor and the tests that link the editor get them too. (Qt links a static
# library's resources through an object library, so they are not dropped.)
set(diagram_icons assemble atomic composite continuous event grasp manual move release track
    wait)
list(TRANSFORM diagram_icons PREPEND "${PROJECT_SOURCE_DIR}/resources/icons/diagram/")
list(TRANSFORM diagram_icons APPEND ".svg")
qt_add_resources(yalta_editor diagram_icons
    PREFIX "/"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES ${diagram_icons})
