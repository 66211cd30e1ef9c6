# radar-characterize end to end: the program against a real lambda-radard on the simulator.
if(TARGET radar-characterize AND TARGET lambda-radard)
  radar_add_test_suite(characterize_tests
    SOURCES characterize_test.cpp characterizeusage_test.cpp programrunner.cpp
    LIBS radar_recording radar_core nlohmann_json::nlohmann_json Threads::Threads)
  add_dependencies(characterize_tests radar-characterize lambda-radard)
endif()
