# The soak (tests/soak/soak_test.cpp): lambda-radard and radar-record as real processes, 16
# clients, RADAR_SOAK_SECONDS long (40 s here, 600 in scripts/soak.sh). It runs alone
# (RUN_SERIAL): it measures the server's memory and whether readers keep up, which other suites
# running beside it on a 2-core machine would disturb.
if(NOT TARGET lambda-radard OR NOT TARGET radar-record)
  return()
endif()
add_executable(soak_tests soak_test.cpp soakclient.cpp childprocess.cpp)
target_link_libraries(soak_tests PRIVATE radar_driver radar_syncclient radar_core nlohmann_json::nlohmann_json
  Threads::Threads GTest::gtest GTest::gtest_main)
target_compile_definitions(soak_tests PRIVATE RADAR_BINARY_DIR="${PROJECT_BINARY_DIR}")
radar_set_warnings(soak_tests)
set_target_properties(soak_tests PROPERTIES AUTOMOC OFF RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(soak_tests lambda-radard radar-record)
gtest_discover_tests(soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS soak)
