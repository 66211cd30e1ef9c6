# Debian packages through CPack (scripts/package.sh runs it; the default build never does).
#   RADAR_PACKAGE=workbench  radar-workbench_<version>_<arch>.deb: the workbench and every tool
#   RADAR_PACKAGE=server     lambda-radard_<version>_<arch>.deb: the server, the command-line
#                            tools and the systemd service (the module's package)
# Runtime dependencies come from what the binaries link (dpkg-shlibdeps); only what no binary
# links (Qt's platform plugins, adduser for the maintainer scripts) is named by hand.

# RADAR_PACKAGE (workbench or server) and RADAR_PACKAGE_MAINTAINER are defined in
# packaging/CMakeLists.txt: they name the doc folder and sign the changelog.

# The package's architecture: the toolchain's (cmake/toolchain-armhf.cmake sets it), else dpkg's.
if(NOT RADAR_DEBIAN_ARCH)
  find_program(RADAR_DPKG dpkg)
  if(RADAR_DPKG)
    execute_process(COMMAND ${RADAR_DPKG} --print-architecture OUTPUT_VARIABLE RADAR_DEBIAN_ARCH
      OUTPUT_STRIP_TRAILING_WHITESPACE)
  else()
    set(RADAR_DEBIAN_ARCH unknown)
  endif()
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The radar workbench developers")
set(CPACK_PACKAGE_CONTACT ${RADAR_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${RADAR_PACKAGE_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${RADAR_DEBIAN_ARCH})
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)

if(RADAR_PACKAGE STREQUAL "workbench")
  set(CPACK_PACKAGE_NAME radar-workbench)
  set(CPACK_COMPONENTS_ALL tools gui)
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "FMCW radar workbench for the IGEP Radar Lambda")
  # CPack puts the summary on the Description line and indents these lines itself (an empty
  # line becomes " ."); Debian wants them under 80 columns.
  set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "A desktop workbench for FMCW radar experiments: interactive lab
tuning with live IF signal, range profile and waterfall, guided sensor
characterization, and live map viewing during drives. Without a radar
everything runs on the built-in physical simulator.

Also contains the radar server lambda-radard and the command-line tools
radar-record, radar-export, radar-map and radar-characterize.")
  # Qt loads its platform plugins (xcb, wayland) at run time: no binary links them.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
  set(CPACK_DEBIAN_PACKAGE_CONFLICTS "lambda-radard")
elseif(RADAR_PACKAGE STREQUAL "server")
  set(CPACK_PACKAGE_NAME lambda-radard)
  set(CPACK_COMPONENTS_ALL tools service)
  set(CPACK_DEBIAN_PACKAGE_SECTION electronics)
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "radar server for the IGEP Radar Lambda module")
  set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "lambda-radard drives the Orion FMCW front end over the module's SPI
bus and serves its frames over SCPI/TCP, as a systemd service running as
its own user. Settings in /etc/default/lambda-radard; a random access
token is made at install time.

Also contains the command-line tools radar-record, radar-export,
radar-map and radar-characterize.")
  # The maintainer scripts' tools: adduser (the system user), init-system-helpers
  # (deb-systemd-helper and deb-systemd-invoke, as dh_installsystemd's scripts use them).
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser, init-system-helpers (>= 1.54~)")
  set(CPACK_DEBIAN_PACKAGE_CONFLICTS "radar-workbench")
  set(radarScripts ${PROJECT_SOURCE_DIR}/packaging/deb/lambda-radard)
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${radarScripts}/postinst ${radarScripts}/prerm ${radarScripts}/postrm
    ${radarScripts}/conffiles)
  set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
else()
  message(FATAL_ERROR "RADAR_PACKAGE is \"${RADAR_PACKAGE}\"; use workbench or server")
endif()
set(CPACK_DEBIAN_FILE_NAME ${CPACK_PACKAGE_NAME}_${PROJECT_VERSION}_${RADAR_DEBIAN_ARCH}.deb)

include(CPack)
