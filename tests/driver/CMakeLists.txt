# The driver's tests: protocol unit tests, server integration tests on loopback, fake-SPI
# register tests, and (GUI builds) the Qt client against a real server.
radar_add_test_suite(driver_tests
  SOURCES configcommandtests.cpp protocoltests.cpp servertests.cpp devicetests.cpp stresstests.cpp serverloadtests.cpp spidevtests.cpp programtests.cpp testserver.cpp
    answerreadertests.cpp syncclientanswertests.cpp syncclientdevicetests.cpp fakeanswerserver.cpp
    framertimingtests.cpp numbertests.cpp accesstests.cpp jsonentrytests.cpp confighistorytests.cpp
  LIBS radar_driver radar_syncclient radar_protocol radar_core nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(driver_tests PROPERTIES AUTOMOC OFF)
if(TARGET radar_recording)
  target_sources(driver_tests PRIVATE replaytests.cpp)
  target_link_libraries(driver_tests PRIVATE radar_recording)
endif()
add_dependencies(driver_tests lambda-radard)

if(TARGET radar_client)
  radar_add_test_suite(driver_client_tests
    SOURCES clienttests.cpp testserver.cpp fakeanswerserver.cpp
    LIBS radar_client radar_driver radar_syncclient radar_core Qt6::Core Qt6::Network Qt6::Test)
endif()

# The fuzzers register their own bounded-time tests (label "fuzz"): driver/fuzz/CMakeLists.txt.
