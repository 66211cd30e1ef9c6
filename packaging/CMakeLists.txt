# packaging/: what `cmake --install` and the Debian packages put beside the programs.
#
# Install components (CPack packs them per package, cmake/RadarPackaging.cmake):
#   tools    lambda-radard, radar-record, radar-export, radar-map, their man pages, the scenes
#   gui      radar-workbench, its man page, desktop entry, icon, AppStream metadata, user docs
#   service  the systemd unit, /etc/default/lambda-radard, the start script, the spidev udev
#            rule (EXCLUDE_FROM_ALL: only the server package installs them, into /etc and /lib)
#
# Resources found at run time, relative to the program's own folder (so any prefix works):
#   PREFIX/share/radar-workbench/scenes/default.json   lambda-radard's and the workbench's default scene
#   PREFIX/share/doc/radar-workbench/user-guide.md     the workbench's Help > User guide

# Which Debian package cpack makes (cmake/RadarPackaging.cmake); defined here because the
# package's name names its documentation folder (Debian: /usr/share/doc/<package>).
if(RADAR_BUILD_GUI)
  set(radarDefaultPackage workbench)
else()
  set(radarDefaultPackage server)
endif()
set(RADAR_PACKAGE ${radarDefaultPackage} CACHE STRING "Which Debian package cpack makes: workbench or server")
set_property(CACHE RADAR_PACKAGE PROPERTY STRINGS workbench server)

set(RADAR_DATA_DIR ${CMAKE_INSTALL_DATADIR}/radar-workbench)
if(RADAR_PACKAGE STREQUAL "server")
  set(RADAR_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/lambda-radard)
else()
  set(RADAR_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/radar-workbench)
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenes/ DESTINATION ${RADAR_DATA_DIR}/scenes
  COMPONENT tools FILES_MATCHING PATTERN "*.json")
# GPL-3.0-or-later (QCustomPlot, which the workbench links, is GPL-3). Debian wants a
# machine-readable copyright that points at /usr/share/common-licenses/GPL-3, not the full text.
install(FILES copyright DESTINATION ${RADAR_DOC_DIR} COMPONENT tools)

# Debian wants a changelog in every package's doc folder; a native package's is changelog.gz.
set(RADAR_PACKAGE_MAINTAINER "Radar workbench maintainers <maintainers@radar-workbench.invalid>"
  CACHE STRING "The Maintainer field of the Debian packages")
if(RADAR_PACKAGE STREQUAL "server")
  set(RADAR_DEB_NAME lambda-radard)
else()
  set(RADAR_DEB_NAME radar-workbench)
endif()
# SOURCE_DATE_EPOCH, when set, makes the date (and so the package) reproducible.
string(TIMESTAMP RADAR_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
find_program(RADAR_GZIP gzip)
if(RADAR_GZIP)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
    COMMAND ${RADAR_GZIP} -9nf -k ${CMAKE_CURRENT_BINARY_DIR}/changelog
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog VERBATIM)
  add_custom_target(debian-changelog ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${RADAR_DOC_DIR} COMPONENT tools)
endif()

if(TARGET radar-workbench)
  install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md ${PROJECT_SOURCE_DIR}/docs/cli.md
    ${PROJECT_SOURCE_DIR}/docs/protocol.md ${PROJECT_SOURCE_DIR}/docs/scene-format.md
    ${PROJECT_SOURCE_DIR}/docs/recording-format.md ${PROJECT_SOURCE_DIR}/docs/mapping.md
    DESTINATION ${RADAR_DOC_DIR} COMPONENT gui)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION ${RADAR_DOC_DIR} COMPONENT gui)
  install(FILES org.radarworkbench.Workbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT gui)
  install(FILES org.radarworkbench.Workbench.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT gui)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/radar-workbench.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT gui)
endif()

# The service: absolute destinations, as a Debian package lays them out.
install(FILES lambda-radard.service DESTINATION /lib/systemd/system COMPONENT service EXCLUDE_FROM_ALL)
install(FILES lambda-radard.default DESTINATION /etc/default RENAME lambda-radard COMPONENT service EXCLUDE_FROM_ALL)
install(FILES 60-lambda-radard-spidev.rules DESTINATION /lib/udev/rules.d COMPONENT service EXCLUDE_FROM_ALL)
install(PROGRAMS lambda-radard-service DESTINATION lib/lambda-radard COMPONENT service EXCLUDE_FROM_ALL)

include(${CMAKE_CURRENT_SOURCE_DIR}/manpages.cmake)

if(RADAR_BUILD_TESTS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/tests/tests.cmake)
endif()
