# What every Qt test suite needs (widgets, app, wizards): one QApplication on the offscreen
# platform and waitFor(). An object library, so that the environment's registration (nothing
# calls it by name) is linked into each suite rather than dropped from a static archive.
add_library(radar_test_qtsupport OBJECT qtenvironment.cpp)
target_include_directories(radar_test_qtsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_test_qtsupport PUBLIC Qt6::Widgets Qt6::Test GTest::gtest)
radar_set_warnings(radar_test_qtsupport)
