# Quick packaging checks in the default test run (scripts/install-deps.sh installs their tools;
# each check is registered only where its tool exists). The packages themselves are built by
# scripts/package.sh, never by the tests.
set(dir ${CMAKE_CURRENT_SOURCE_DIR}/tests)

find_program(RADAR_DESKTOP_FILE_VALIDATE desktop-file-validate)
if(RADAR_DESKTOP_FILE_VALIDATE)
  add_test(NAME packaging.desktop_entry_valid
    COMMAND bash ${dir}/strict.sh ${RADAR_DESKTOP_FILE_VALIDATE} ${CMAKE_CURRENT_SOURCE_DIR}/org.radarworkbench.Workbench.desktop)
endif()
find_program(RADAR_APPSTREAMCLI appstreamcli)
if(RADAR_APPSTREAMCLI)
  add_test(NAME packaging.appstream_valid
    COMMAND bash ${dir}/appstream_test.sh ${RADAR_APPSTREAMCLI} ${CMAKE_CURRENT_SOURCE_DIR}/org.radarworkbench.Workbench.metainfo.xml
      ${PROJECT_VERSION})
endif()
find_program(RADAR_SYSTEMD_ANALYZE systemd-analyze)
if(RADAR_SYSTEMD_ANALYZE)
  add_test(NAME packaging.service_unit_verifies
    COMMAND bash ${dir}/verify_unit.sh ${CMAKE_CURRENT_SOURCE_DIR})
endif()
add_test(NAME packaging.service_start_script
  COMMAND bash ${dir}/service_script_test.sh ${CMAKE_CURRENT_SOURCE_DIR} $<TARGET_FILE:lambda-radard>)
add_test(NAME packaging.install_tree
  COMMAND bash ${dir}/install_test.sh ${CMAKE_BINARY_DIR} "${RADAR_MAN_PROGRAMS}")
set_tests_properties(packaging.install_tree packaging.service_start_script PROPERTIES TIMEOUT 120)
