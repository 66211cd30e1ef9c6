radar_add_test_suite(core_tests
  SOURCES
    cfar_test.cpp
    configjson_test.cpp
    derivedparams_test.cpp
    detector_test.cpp
    framecodec_test.cpp
    ifprocessor_test.cpp
    sharpening_test.cpp
    subbinrefiner_test.cpp
    trianglepairing_test.cpp
    validation_test.cpp
    synthetictone.cpp
  LIBS radar_core)
