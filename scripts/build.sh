#!/usr/bin/env bash
# Configures and builds the whole tree into build/ (Release). Extra arguments go to CMake's
# configure step, e.g. scripts/build.sh -DRADAR_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
# A compiler cache, where one is installed, makes rebuilds after a pull take seconds.
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@"
cmake --build build -j"$jobs"
