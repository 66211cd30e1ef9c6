#!/usr/bin/env bash
# Fails when a build file, source, test, script or doc of the project names a path outside its
# own tree. The project must build, run, pass its tests and read well from a clone alone: a
# path that points beside the clone works on the machine that wrote it and nowhere else.
#
#   scripts/check-paths.sh [ROOT]    (default: the repository this script is in)
#
# What counts as leaving the tree:
#   - a relative path ("../x", "../../x") in a file that, resolved from that file's folder,
#     lands outside ROOT (markdown links, includes, CMake, scripts alike);
#   - a CMake or C++ path built from the source directory that climbs out of it
#     (`${PROJECT_SOURCE_DIR}/..`, `RADAR_SOURCE_DIR "/..`);
#   - an absolute path into a developer's workspace or home (/work/, /home/, /root/);
#   - the team's workshop folder beside the clone by name (shared/spec, shared/scenes, ...).
# Paths the programs use at run time relative to their own binary (`app + "/../share"`) are
# fine: they do not start with "../" and stay inside an installation.
set -uo pipefail

root=${1:-"$(cd "$(dirname "$0")/.." && pwd)"}
root=$(cd "$root" && pwd -P)

list_files() {
  if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1 \
      && [ "$(git -C "$root" rev-parse --show-toplevel)" = "$root" ]; then
    git -C "$root" ls-files --cached --others --exclude-standard
  else
    (cd "$root" && find . -type f -not -path './.git/*' -not -path './build*' | sed 's|^\./||')
  fi
}

is_text_source() {
  case "$1" in
    *.cpp|*.h|*.hpp|*.c|*.cmake|*CMakeLists.txt|*.sh|*.md|*.txt|*.json|*.qrc|*.ts|*.ui|*.py|*.yaml|*.yml|*.desktop|*.in|run|.ci/*) return 0 ;;
    *) return 1 ;;
  esac
}

failures=0
report() {
  echo "check-paths: $1:$2: names a path outside the repository: $3" >&2
  failures=$((failures + 1))
}

files=()
while IFS= read -r file; do
  [ -f "$root/$file" ] && is_text_source "$file" && files+=("$file")
# The checker and its own test name bad paths on purpose.
done < <(list_files | grep -vE '^(build[^/]*/|scripts/check-paths\.sh$|tests/repository/)')

cd "$root" || exit 1
# Relative paths that climb ("../x"): fine only when, resolved from the file's own folder, they
# stay inside the tree and exist there ("docs/../spec" would be the tree's spec/, which does not exist).
while IFS=: read -r file line match; do
  [ -n "$match" ] || continue
  target=$(realpath -m "$(dirname "$root/$file")/$match")
  case "$target/" in
    "$root"/*) [ -e "$target" ] && continue ;;
  esac
  report "$file" "$line" "$match"
done < <(printf '%s\0' "${files[@]}" | xargs -0 grep -HnoE '(^|[^A-Za-z0-9_./}"+-])(\.\./)+[A-Za-z0-9_.-]+(/[A-Za-z0-9_.-]+)*' \
           | sed -E 's/^([^:]+):([0-9]+):[^.]*/\1:\2:/')
# Source-directory paths that climb out of the tree, and absolute paths into a workspace or home.
while IFS=: read -r file line match; do
  report "$file" "$line" "$match"
done < <(printf '%s\0' "${files[@]}" | xargs -0 grep -HnoE 'SOURCE_DIR\}?"?[[:space:]]*"?/\.\.(/|"|$)|(^|[[:space:]"'"'"'(=`])/(work|home|root)/[A-Za-z0-9_.-]+|(^|[^A-Za-z0-9_./-])shared/(spec|scenes|reference|hooks)\b')

if [ "$failures" -gt 0 ]; then
  echo "check-paths: $failures path(s) outside the repository; ship what is needed inside it (scenes in resources/scenes/, contracts in docs/)" >&2
  exit 1
fi
echo "check-paths: ${#files[@]} files checked, none names a path outside the repository"
