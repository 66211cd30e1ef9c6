file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
radar_add_test_suite(core_tests SOURCES ${core_test_sources} LIBS radar_core PkgConfig::FFTW3F)
