# scpi_fuzzer: libFuzzer over the server's command path (clang only). The protocol and command
# sources are compiled here with the fuzzer's coverage and sanitizers; core stays as it is.
set(_driver ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_executable(scpi_fuzzer
  scpifuzzer.cpp
  ${_driver}/protocol/commandtable.cpp
  ${_driver}/protocol/errorqueue.cpp
  ${_driver}/protocol/messageframer.cpp
  ${_driver}/protocol/parameters.cpp
  ${_driver}/protocol/scpierror.cpp
  ${_driver}/protocol/scpiparser.cpp
  ${_driver}/server/acquisitionengine.cpp
  ${_driver}/server/commandhandler.cpp
  ${_driver}/server/commandmeasure.cpp
  ${_driver}/server/fakebackend.cpp
  ${_driver}/server/framering.cpp
  ${_driver}/server/motionaxis.cpp
  ${_driver}/server/motiondevices.cpp
  ${_driver}/server/tonegenerator.cpp
)
target_include_directories(scpi_fuzzer PRIVATE ${_driver}/protocol ${_driver}/server)
target_link_libraries(scpi_fuzzer PRIVATE radar_core nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(scpi_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
target_link_options(scpi_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
set_target_properties(scpi_fuzzer PROPERTIES AUTOMOC OFF RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
radar_set_warnings(scpi_fuzzer)
