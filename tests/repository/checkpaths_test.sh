#!/usr/bin/env bash
# scripts/check-paths.sh on small made-up trees: it passes a tree whose paths stay inside and
# fails one for each way of pointing outside, naming the file and line.
set -uo pipefail
checker="$(cd "$(dirname "$0")/../.." && pwd)/scripts/check-paths.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0

make_tree() { # a clean tree: relative links that stay inside and exist
  rm -rf "$work/tree"; mkdir -p "$work/tree/docs" "$work/tree/app" "$work/tree/resources/scenes"
  echo '{}' > "$work/tree/resources/scenes/a.json"
  printf 'See [the readme](../README.md) and `../resources/scenes/a.json`.\n' > "$work/tree/docs/guide.md"
  echo '# readme' > "$work/tree/README.md"
  printf 'auto p = app + "/../share/radar-workbench/scenes";\n#include "../app/x.h"\n' > "$work/tree/app/x.cpp"
  echo '#pragma once' > "$work/tree/app/x.h"
}

expect() { # expect pass|fail FILE CONTENT
  make_tree
  [ -n "$2" ] && mkdir -p "$(dirname "$work/tree/$2")" && printf '%s\n' "$3" > "$work/tree/$2"
  out=$(bash "$checker" "$work/tree" 2>&1); rc=$?
  if [ "$1" = pass ] && [ $rc -ne 0 ]; then
    echo "FAIL: expected a pass for ${2:-the clean tree}: $out"; status=1
  elif [ "$1" = fail ] && { [ $rc -eq 0 ] || ! grep -q "$2:1:" <<<"$out"; }; then
    echo "FAIL: expected $2 line 1 to be reported for: $3 (got: $out)"; status=1
  fi
}

expect pass "" ""
expect fail docs/contract.md 'The contract is `../workshop/spec/protocol.md`.'
expect fail docs/deep.md 'See ../../outside/file.txt'
expect fail tests/CMakeLists.txt 'add_compile_definitions(DIR="${PROJECT_SOURCE_DIR}/../workshop")'
expect fail app/y.cpp 'const char *scene = RADAR_SOURCE_DIR "/../workshop/scenes/a.json";'
expect fail scripts/run.sh 'cp /work/main/x /tmp/'
expect fail app/z.h '// the programs (shared/spec/cli.md)'
expect fail docs/missing.md 'See [nothing](../resources/scenes/missing.json).'

[ $status -eq 0 ] && echo "checkpaths_test: 8 passed, 0 failed"
exit $status
