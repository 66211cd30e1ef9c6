# libFuzzer targets (clang, configure with -DRADAR_FUZZ=ON: see cmake/RadarSanitizers.cmake; the
# libraries they call are then instrumented too). Each fuzzer is also a ctest test with the label
# "fuzz" that runs for a bounded time from its committed seed corpus (corpus/<name>/, small
# hand-made valid inputs); scripts/test.sh runs them all with `ctest -L fuzz`.
if(NOT RADAR_FUZZ)
  return()
endif()

set(RADAR_FUZZ_SECONDS 18 CACHE STRING "Seconds each fuzzer runs as a ctest test")
# `cmake --build <dir> --target fuzzers` builds them all and nothing else.
add_custom_target(fuzzers)

# radar_add_fuzzer(<name> SOURCES files... LIBS libs... [DICT file] [MAX_LEN bytes] [SECONDS n]
#                  [DEFINES defs...])
# builds <name>_fuzzer into build/tests and registers the test <name>_fuzzer. New inputs the run
# finds go to the build tree (build/driver/fuzz/corpus/<name>), never into the committed seeds;
# a crashing input lands in build/driver/fuzz/artifacts/<name>/ and the test fails.
function(radar_add_fuzzer name)
  cmake_parse_arguments(ARG "" "DICT;MAX_LEN;SECONDS" "SOURCES;LIBS;DEFINES" ${ARGN})
  set(target ${name}_fuzzer)
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS})
  target_compile_definitions(${target} PRIVATE ${ARG_DEFINES})
  radar_set_warnings(${target})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES AUTOMOC OFF RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_dependencies(fuzzers ${target})

  set(seconds ${RADAR_FUZZ_SECONDS})
  if(ARG_SECONDS)
    set(seconds ${ARG_SECONDS})
  endif()
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  file(MAKE_DIRECTORY ${work} ${artifacts})
  set(args -max_total_time=${seconds} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
           -artifact_prefix=${artifacts}/)
  if(ARG_MAX_LEN) # else libFuzzer keeps inputs to the size of the largest seed
    list(APPEND args -max_len=${ARG_MAX_LEN})
  endif()
  if(ARG_DICT)
    list(APPEND args -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${ARG_DICT})
  endif()
  add_test(NAME ${target} COMMAND ${target} ${args} ${work} ${seeds})
  math(EXPR limit "${seconds} + 120")
  # UBSan findings end the run like crashes do (the build has -fno-sanitize-recover too).
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT ${limit}
    ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endfunction()

# The server's command path (framing, parsing, execution, error queue) without the network,
# once against the fake backend and once against the simulator, so SIM:* reach the scene parser.
radar_add_fuzzer(scpi SOURCES scpifuzzer.cpp LIBS radar_driver DICT scpi.dict MAX_LEN 16384)
radar_add_fuzzer(scpisim SOURCES scpifuzzer.cpp LIBS radar_driver DICT scpi.dict MAX_LEN 16384 DEFINES RADAR_FUZZ_SIM=1)
# The JSON documents users hand in: scenes (SIM:SCEN, --scene) and configurations (CONF:ALL, presets).
radar_add_fuzzer(scene SOURCES scenefuzzer.cpp LIBS radar_sim DICT json.dict MAX_LEN 16384)
radar_add_fuzzer(configjson SOURCES configjsonfuzzer.cpp LIBS radar_core DICT json.dict MAX_LEN 16384)
# RLF1 frame blocks from the wire and from recordings: decoding never trusts the bytes.
radar_add_fuzzer(framecodec SOURCES framecodecfuzzer.cpp LIBS radar_core)
# Recordings damaged on disk or odd from other tools: open, read every table and frame, replay.
radar_add_fuzzer(recording SOURCES recordingfuzzer.cpp LIBS radar_recording SQLite::SQLite3 DICT recording.dict MAX_LEN 4096)
# The clients' answer reader: any bytes a server may send, cut anywhere, read as text or blocks.
radar_add_fuzzer(answerreader SOURCES answerreaderfuzzer.cpp LIBS radar_wire MAX_LEN 4096)
