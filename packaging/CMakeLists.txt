# Installation (GNUInstallDirs) and the Debian packages (CPack's DEB generator).
#
# Two packages: yalta (the headless tool, its man page and completion, the example plans
# and the world file) and yalta-studio (the desktop program and its desktop integration),
# which depends on yalta. yalta alone pulls in no Qt, for a robot's computer or a CI
# machine without a display. `cmake --build build --target package` writes both .debs.
include(GNUInstallDirs)

set(YALTA_PACKAGE_MAINTAINER "YALTA Studio maintainers <yalta-studio@example.org>"
    CACHE STRING "The Maintainer field of the Debian packages")
set(YALTA_HOMEPAGE "https://yalta.example.org/" CACHE STRING "The project's home page")
set(YALTA_SCREENSHOT_URL "https://yalta.example.org/screenshots/yalta-studio.png"
    CACHE STRING "Where packaging/yalta-studio.png is published, for the AppStream metadata")

# Where the package puts the examples; the man pages name it.
set(yalta_package_datadir /usr/${CMAKE_INSTALL_DATADIR}/yalta)
set(gen ${CMAKE_CURRENT_BINARY_DIR})

# The man pages and bash completions, written from the tables --help prints.
set(generated)
foreach(program yalta yalta-studio)
    add_custom_command(
        OUTPUT ${gen}/${program}.1 ${gen}/${program}.1.gz
        COMMAND yalta_help_tool man ${program} ${PROJECT_VERSION} ${yalta_package_datadir}
                ${gen}/${program}.1
        COMMAND gzip -9nkf ${gen}/${program}.1
        DEPENDS yalta_help_tool
        COMMENT "Writing the man page ${program}(1)"
        VERBATIM)
    add_custom_command(
        OUTPUT ${gen}/completions/${program}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/completions
        COMMAND yalta_help_tool completion ${program} ${PROJECT_VERSION} ${yalta_package_datadir}
                ${gen}/completions/${program}
        DEPENDS yalta_help_tool
        COMMENT "Writing the bash completion of ${program}"
        VERBATIM)
    list(APPEND generated ${gen}/${program}.1.gz ${gen}/completions/${program})
endforeach()
add_custom_target(yalta_man_pages ALL DEPENDS ${generated})

# A Debian native package's changelog and copyright, per package.
foreach(package yalta yalta-studio)
    configure_file(changelog.in ${gen}/${package}/changelog @ONLY)
    add_custom_command(
        OUTPUT ${gen}/${package}/changelog.gz
        COMMAND gzip -9nkf ${gen}/${package}/changelog
        DEPENDS ${gen}/${package}/changelog
        VERBATIM)
endforeach()
add_custom_target(yalta_package_docs ALL DEPENDS ${gen}/yalta/changelog.gz
                                                 ${gen}/yalta-studio/changelog.gz)

# No RPATH: every library the programs link is a system one, and lintian refuses the
# $ORIGIN one that qt_standard_project_setup() puts in CMAKE_INSTALL_RPATH.
set_target_properties(yalta PROPERTIES INSTALL_RPATH "")
if(TARGET yalta-studio)
    set_target_properties(yalta-studio PROPERTIES INSTALL_RPATH "")
endif()

# yalta
install(TARGETS yalta RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
install(FILES ${gen}/yalta.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT cli)
install(FILES ${gen}/completions/yalta
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT cli)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plans/ DESTINATION ${CMAKE_INSTALL_DATADIR}/yalta/plans
        COMPONENT cli FILES_MATCHING PATTERN "*.yalta" PATTERN "*.bridge.json")
install(FILES ${PROJECT_SOURCE_DIR}/resources/default.world.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/yalta COMPONENT cli)
install(FILES copyright ${gen}/yalta/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/yalta
        COMPONENT cli)

# yalta-studio
if(TARGET yalta-studio)
    configure_file(org.yalta.Studio.metainfo.xml.in ${gen}/org.yalta.Studio.metainfo.xml @ONLY)
    install(TARGETS yalta-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT studio)
    install(FILES ${gen}/yalta-studio.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
            COMPONENT studio)
    install(FILES ${gen}/completions/yalta-studio
            DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT studio)
    install(FILES org.yalta.Studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
            COMPONENT studio)
    install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/yalta-studio.svg
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT studio)
    install(FILES yalta-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
            RENAME yalta.xml COMPONENT studio)
    install(FILES ${gen}/org.yalta.Studio.metainfo.xml
            DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT studio)
    install(FILES copyright ${gen}/yalta-studio/changelog.gz
            DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/yalta-studio COMPONENT studio)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME yalta)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "YALTA Studio")
set(CPACK_PACKAGE_CONTACT ${YALTA_PACKAGE_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL cli)
if(TARGET yalta-studio)
    list(APPEND CPACK_COMPONENTS_ALL studio)
endif()
set(CPACK_COMPONENT_STUDIO_DEPENDS cli)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${YALTA_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${YALTA_HOMEPAGE})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
set(CPACK_DEBIAN_CLI_PACKAGE_NAME yalta)
set(CPACK_DEBIAN_STUDIO_PACKAGE_NAME yalta-studio)
# CPack indents the lines after the summary and turns an empty line into " .".
set(CPACK_DEBIAN_CLI_DESCRIPTION
    "plans for computer-assisted teleoperation (command-line tool)
YALTA is a graphical plan language for computer-assisted teleoperation
(INRIA report RR-1258): sequences, parallel branches with synchronisation
rules, conditionals, loops, operator alternatives, events and actions.

yalta checks, formats, draws, runs and simulates YALTA plans without a
display, against a simulated robot and world or an environment script.
Example plans are in /usr/share/yalta/plans.")
set(CPACK_DEBIAN_STUDIO_DESCRIPTION
    "plans for computer-assisted teleoperation (editor and monitor)
YALTA is a graphical plan language for computer-assisted teleoperation
(INRIA report RR-1258): sequences, parallel branches with synchronisation
rules, conditionals, loops, operator alternatives, events and actions.

YALTA Studio draws and edits plans as diagrams, simulates them, and
supervises their execution against a simulated robot and world.")
include(CPack)
