# radar-characterize end to end: the program against a real lambda-radard on the simulator.
if(TARGET radar-characterize AND TARGET lambda-radard)
  radar_add_test_suite(characterize_tests
    SOURCES characterize_test.cpp characterizeusage_test.cpp programrunner.cpp
    LIBS radar_recording radar_core nlohmann_json::nlohmann_json Threads::Threads)
  add_dependencies(characterize_tests radar-characterize lambda-radard)
  # Whether this build's radar-characterize writes --pdf (it links Qt Gui only when found).
  get_target_property(characterize_defs radar-characterize COMPILE_DEFINITIONS)
  if(characterize_defs MATCHES "RADAR_CHARACTERIZE_PDF")
    target_compile_definitions(characterize_tests PRIVATE RADAR_CHARACTERIZE_PDF)
  endif()
endif()
