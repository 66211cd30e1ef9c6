# radar-bench: Google Benchmark programs, every figure a ratio against a baseline measured in
# the same run. Each area's benchmarks join when its library exists.
find_package(benchmark REQUIRED)
add_executable(radar-bench ifpipeline_bench.cpp)
target_link_libraries(radar-bench PRIVATE radar_core PkgConfig::FFTW3F benchmark::benchmark benchmark::benchmark_main)
radar_set_warnings(radar-bench)

foreach(area sim recording mapping driver)
  if(TARGET radar_${area} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}_bench.cpp)
    target_sources(radar-bench PRIVATE ${area}_bench.cpp)
    target_link_libraries(radar-bench PRIVATE radar_${area})
  endif()
endforeach()
# The map view's paint and tile update (widgets/ map view, Qt offscreen).
if(TARGET radar_widgets)
  target_sources(radar-bench PRIVATE mapview_bench.cpp)
  target_link_libraries(radar-bench PRIVATE radar_widgets)
endif()
