if(TARGET radar_workbench_lib)
  radar_add_test_suite(app_tests
    SOURCES
      cli_test.cpp
      endtoend_test.cpp
      mainwindow_test.cpp
      options_test.cpp
      recordreplay_test.cpp
      tokenprompt_test.cpp
      locale_test.cpp
      mapfeeder_test.cpp
      poseage_test.cpp
      fastdrive_test.cpp
      mapwindow_test.cpp
      rangecalibration_test.cpp
    LIBS radar_workbench_lib radar_mapinputs radar_sim radar_test_qtsupport Qt6::Test)
  # The command-line tests run the program itself.
  add_dependencies(app_tests radar-workbench)
endif()
