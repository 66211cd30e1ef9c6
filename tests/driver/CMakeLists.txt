# The driver's tests: protocol unit tests, server integration tests on loopback, fake-SPI
# register tests, and (GUI builds) the Qt client against a real server.
radar_add_test_suite(driver_tests
  SOURCES configcommandtests.cpp protocoltests.cpp servertests.cpp devicetests.cpp stresstests.cpp serverloadtests.cpp spidevtests.cpp programtests.cpp testserver.cpp
    answerreadertests.cpp syncclientanswertests.cpp syncclientdevicetests.cpp fakeanswerserver.cpp
    framertimingtests.cpp numbertests.cpp accesstests.cpp jsonentrytests.cpp confighistorytests.cpp drivestamptests.cpp drivepacetests.cpp
    servicetests.cpp
  LIBS radar_driver radar_syncclient radar_protocol radar_core nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(driver_tests PROPERTIES AUTOMOC OFF)
if(TARGET radar_recording)
  target_sources(driver_tests PRIVATE replaytests.cpp)
  target_link_libraries(driver_tests PRIVATE radar_recording)
endif()
add_dependencies(driver_tests lambda-radard)

# A simulated drive through lambda-radard and radar-record, mapped with radar-map's code.
if(TARGET radar-record AND TARGET radar_mapinputs)
  radar_add_test_suite(drive_map_tests
    SOURCES drivemaptests.cpp ${PROJECT_SOURCE_DIR}/tests/soak/childprocess.cpp
    LIBS radar_mapinputs radar_mapping radar_sim radar_recording radar_syncclient radar_core nlohmann_json::nlohmann_json Threads::Threads)
  target_include_directories(drive_map_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/soak)
  set_target_properties(drive_map_tests PROPERTIES AUTOMOC OFF)
  add_dependencies(drive_map_tests lambda-radard radar-record)
endif()

if(TARGET radar_client)
  radar_add_test_suite(driver_client_tests
    SOURCES clienttests.cpp testserver.cpp fakeanswerserver.cpp
    LIBS radar_client radar_driver radar_syncclient radar_core Qt6::Core Qt6::Network Qt6::Test)
endif()

# The fuzzers register their own bounded-time tests (label "fuzz"): driver/fuzz/CMakeLists.txt.
