# radar_core: the engine's foundation, no Qt. Configuration model, derived physics, frames,
# IF processing and detection.
add_library(radar_core STATIC
  cfar.cpp
  configjson.cpp
  derivedparams.cpp
  detector.cpp
  fftplan.cpp
  framecodec.cpp
  ifprocessor.cpp
  jsonparse.cpp
  kernels.cpp
  numbertext.cpp
  radarconfig.cpp
  rangecalibration.cpp
  scpitoken.cpp
  sharpening.cpp
  signalchain.cpp
  spectrumpipeline.cpp
  subbinrefiner.cpp
  trianglepairing.cpp
  validation.cpp
  window.cpp
)
add_library(radar::core ALIAS radar_core)
# Headers are included by file name: this folder is the public interface, and the generated
# version header (radar/version.h) sits on the path beside it.
target_include_directories(radar_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(radar_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::FFTW3F Threads::Threads)
radar_set_warnings(radar_core)
