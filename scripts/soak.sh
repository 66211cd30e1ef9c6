#!/usr/bin/env bash
# The full soak (tests/soak): lambda-radard --backend sim --fast, 16 clients, radar-record and config changes for 10 minutes (or $1 seconds); ctest runs a 40 s version.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
jobs=$(nproc 2>/dev/null || echo 2)
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build-soak -DCMAKE_BUILD_TYPE=Release -DRADAR_BUILD_GUI=OFF -DRADAR_BUILD_BENCH=OFF \
  "${launcher[@]}" > build-soak.log 2>&1 || { cat build-soak.log; exit 1; }
cmake --build build-soak --target soak_tests lambda-radard radar-record -j"$jobs" >> build-soak.log 2>&1 \
  || { tail -50 build-soak.log; exit 1; }
RADAR_SOAK_SECONDS=$seconds build-soak/tests/soak_tests
