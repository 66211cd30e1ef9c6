#!/usr/bin/env bash
# Passes the tests on a fresh Debian 12 machine: install what is missing, build, run ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
# The fuzzers need clang's libFuzzer: their own build, every library instrumented (RADAR_FUZZ),
# each fuzzer run for a bounded time (RADAR_FUZZ_SECONDS, 18 s; all of them about 2 minutes).
if command -v clang++ >/dev/null 2>&1; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DRADAR_BUILD_GUI=OFF \
    -DRADAR_BUILD_BENCH=OFF -DRADAR_FUZZ=ON > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
  cmake --build build-fuzz --target fuzzers -j"$jobs" >> build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
  ctest --test-dir build-fuzz -L fuzz --output-on-failure
fi
# Widget tests need no display: Qt's offscreen platform. The whole suite runs last, so its
# summary is the run's closing line.
export QT_QPA_PLATFORM=offscreen
ctest --test-dir build --output-on-failure -j"$jobs"
