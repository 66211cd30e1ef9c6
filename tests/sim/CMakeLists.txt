file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
radar_add_test_suite(sim_tests SOURCES ${sim_test_sources} LIBS radar_sim radar_characterization radar_core)
