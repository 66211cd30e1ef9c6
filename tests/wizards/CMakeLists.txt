if(TARGET radar_wizards)
  radar_add_test_suite(wizards_tests
    SOURCES
      models_test.cpp
      runner_test.cpp
      qtinstrument_test.cpp
      ptuarrival_test.cpp
      reportlayout_test.cpp
      czech_test.cpp
      wizard_test.cpp
      rangecalibration_test.cpp
      screenshots_test.cpp
    LIBS radar_wizards radar_driver radar_recording radar_test_qtsupport Qt6::Test)
  # czech_test.cpp reads the workbench's Czech translation file.
  if(TARGET radar-workbench_lrelease)
    add_dependencies(wizards_tests radar-workbench_lrelease)
  endif()
endif()
