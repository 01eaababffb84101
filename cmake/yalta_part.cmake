# yalta_part_headers(TARGET FOLDER NAME): gives a part's target an include folder of its
# own. Sources name a part's headers by the part ("exec/interpreter.h"); the parts sit side
# by side in the source tree, so exporting a common parent folder would let any file reach
# any part. Instead each target exports a folder of its own in the build tree that holds one
# link, NAME, to the part's sources: a file sees a part's headers only when its target links
# that part, and the links follow the layer map (docs/architecture.md).
function(yalta_part_headers target folder name)
    set(root ${PROJECT_BINARY_DIR}/include/${target})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${folder} ${root}/${name} SYMBOLIC)
    target_include_directories(${target} PUBLIC ${root})
endfunction()

# yalta_core_part(NAME SOURCES... [PUBLIC parts...] [PRIVATE parts...]): one part of the
# Qt-free core, core/NAME, as the static library yalta_NAME (alias yalta::NAME). PUBLIC
# names the parts its headers include, PRIVATE the ones only its sources do.
function(yalta_core_part name)
    cmake_parse_arguments(PARSE_ARGV 1 part "" "" "SOURCES;PUBLIC;PRIVATE")
    add_library(yalta_${name} STATIC ${part_SOURCES})
    add_library(yalta::${name} ALIAS yalta_${name})
    yalta_part_headers(yalta_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${name})
    target_link_libraries(yalta_${name} PUBLIC ${part_PUBLIC} PRIVATE ${part_PRIVATE} yalta::warnings)
endfunction()
