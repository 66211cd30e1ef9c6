#!/usr/bin/env bash
# Configures and builds the whole tree into build/ (Release). Extra arguments go to CMake's
# configure step, e.g. scripts/build.sh -DRADAR_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j"$jobs"
