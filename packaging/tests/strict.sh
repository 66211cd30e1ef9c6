#!/usr/bin/env bash
# Runs a validator and fails on any output at all (desktop-file-validate exits 0 on hints).
set -euo pipefail
out=$("$@" 2>&1) || { echo "$out"; exit 1; }
if [ -n "$out" ]; then
  echo "$out"
  exit 1
fi
echo "valid: ${*: -1}"
