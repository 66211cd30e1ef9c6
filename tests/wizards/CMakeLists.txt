if(TARGET radar_wizards)
  radar_add_test_suite(wizards_tests
    SOURCES
      qtenvironment.cpp
      models_test.cpp
      runner_test.cpp
      qtinstrument_test.cpp
      wizard_test.cpp
      screenshots_test.cpp
    LIBS radar_wizards radar_driver radar_recording Qt6::Test)
endif()
