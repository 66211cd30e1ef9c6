radar_add_test_suite(mapping_tests
  SOURCES
    grid_test.cpp
    locale_test.cpp
    interpretation_test.cpp
    iteration_test.cpp
    output_test.cpp
    params_test.cpp
    quality_test.cpp
    radarmap_test.cpp
    update_test.cpp
    focused_test.cpp
    framemeasurer_test.cpp
    readers_test.cpp
    wallbridge_test.cpp
    shadowrays_test.cpp
    focusedrecall_test.cpp
    qualityimage_test.cpp
  LIBS radar_mapinputs radar_mapping radar_sim radar_recording ZLIB::ZLIB Threads::Threads)
if(TARGET radar-map)
  add_dependencies(mapping_tests radar-map)
endif()
