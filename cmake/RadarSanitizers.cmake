# Sanitizer and fuzzing flags of the whole build (scripts/sanitize.sh, the fuzz build of
# scripts/test.sh). Included by RadarWarnings.cmake; radar_set_warnings() applies them per target.
#
# RADAR_SANITIZE: OFF, address (ASan + UBSan; ON means the same, as it always did) or thread (TSan).
# RADAR_FUZZ (clang only): every project target is compiled with libFuzzer's coverage
# (fuzzer-no-link) and ASan + UBSan, so the fuzzers in driver/fuzz are guided by, and check, the
# libraries they call rather than only their own few lines; also builds driver/fuzz.
set(RADAR_SANITIZE OFF CACHE STRING "Sanitizers: OFF, address (ASan+UBSan) or thread (TSan)")
set_property(CACHE RADAR_SANITIZE PROPERTY STRINGS OFF address thread)
option(RADAR_FUZZ "Build the libFuzzer targets of driver/fuzz, all code instrumented (clang only)" OFF)

string(TOLOWER "${RADAR_SANITIZE}" _radar_sanitize)
if(_radar_sanitize MATCHES "^(on|yes|true|1|address)$")
  set(_radar_sanitizers -fsanitize=address,undefined)
elseif(_radar_sanitize STREQUAL "thread")
  set(_radar_sanitizers -fsanitize=thread)
elseif(_radar_sanitize MATCHES "^(off|no|false|0|)$")
  set(_radar_sanitizers "")
else()
  message(FATAL_ERROR "RADAR_SANITIZE=${RADAR_SANITIZE}: allowed are OFF, address (or ON) and thread")
endif()
set(RADAR_SANITIZER_COMPILE_FLAGS ${_radar_sanitizers})

# TSan's shadow memory needs the classic address layout; with the high mmap randomisation of
# recent kernels every TSan program dies at start ("unexpected memory mapping"), gtest's test
# discovery after the link included. Run them with ASLR off: CMake starts test executables, at
# discovery and under ctest, through the "emulator".
if(_radar_sanitize STREQUAL "thread")
  find_program(RADAR_SETARCH setarch)
  if(RADAR_SETARCH)
    set(CMAKE_CROSSCOMPILING_EMULATOR ${RADAR_SETARCH} ${CMAKE_HOST_SYSTEM_PROCESSOR} -R)
  endif()
  # The resolvers of target_clones (core/kernels.cpp, the simulator, the mapper) run while the
  # program is relocated, before the TSan runtime is up, and crash it when instrumented. TSan
  # builds look for races, not speed: only the default version is built (the attribute becomes
  # a harmless `unused`).
  list(APPEND RADAR_SANITIZER_COMPILE_FLAGS "-Dtarget_clones(...)=unused")
endif()

if(RADAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RADAR_FUZZ needs clang's libFuzzer: configure with CC=clang CXX=clang++")
  endif()
  if(_radar_sanitize STREQUAL "thread")
    message(FATAL_ERROR "RADAR_FUZZ runs the fuzzers under ASan + UBSan; it cannot be combined with RADAR_SANITIZE=thread")
  endif()
  # fuzzer-no-link: coverage only; the fuzzers themselves link libFuzzer (radar_add_fuzzer).
  set(_radar_sanitizers -fsanitize=address,undefined)
  # No recovery: undefined behaviour ends the run with a crash input, like a memory error.
  set(RADAR_SANITIZER_COMPILE_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
endif()

if(_radar_sanitizers)
  # -g: reports name lines, not only functions; the frame pointer keeps the stacks cheap to walk.
  list(APPEND RADAR_SANITIZER_COMPILE_FLAGS -fno-omit-frame-pointer -g)
  # Sanitizers must be on the link line of every executable too, not only the libraries.
  add_link_options(${_radar_sanitizers})
endif()

# radar_apply_sanitizers(target): the flags above on one target (called by radar_set_warnings).
function(radar_apply_sanitizers target)
  if(RADAR_SANITIZER_COMPILE_FLAGS)
    target_compile_options(${target} PRIVATE ${RADAR_SANITIZER_COMPILE_FLAGS})
  endif()
endfunction()
