# One GoogleTest executable per area, each registered with ctest test by test.
include(GoogleTest)

# radar_add_test_suite(NAME SOURCES... LIBS libs...)
function(radar_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RADAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RADAR_BINARY_DIR="${PROJECT_BINARY_DIR}")
  radar_set_warnings(${name})
  # Test binaries stay out of build/bin, which holds the programs users run.
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# The Qt suites' one QApplication and waitFor() (tests/support), shared by widgets, app, wizards.
if(RADAR_BUILD_GUI)
  add_subdirectory(support)
endif()

foreach(area core characterization sim recording mapping driver widgets app soak characterize wizards)
  set(part ${area})
  if(area MATCHES "^(characterization|sim|recording|mapping)$")
    set(part core/${area})
  endif()
  if(part IN_LIST RADAR_SKIP_PARTS OR (area MATCHES "^(widgets|app|wizards)$" AND NOT RADAR_BUILD_GUI))
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The project needs nothing outside its own tree: no build file, source, test or doc may name a
# path beside the clone (scripts/check-paths.sh), and the check itself catches each kind.
add_test(NAME repository.paths_stay_inside COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-paths.sh ${PROJECT_SOURCE_DIR})
add_test(NAME repository.path_check_catches_outside_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repository/checkpaths_test.sh)
