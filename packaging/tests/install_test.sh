#!/usr/bin/env bash
# cmake --install into a fresh prefix: every program of build/bin (radar-bench, a developer's
# tool, excepted) with a man page that carries each option of its --help, the scenes, and in GUI
# builds the desktop entry, icon, AppStream metadata and user guide. Then the installed server
# must serve the installed default scene, not the source tree's.
# Usage: install_test.sh BUILD_DIR "MAN_PROGRAMS"
set -euo pipefail
build=$1 manPrograms=${2:-}
prefix=$(mktemp -d)
pid=
cleanup() {
  [ -n "$pid" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null
  rm -rf "$prefix"
}
trap cleanup EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$prefix/install.log" || { cat "$prefix/install.log"; fail "cmake --install failed"; }

for program in "$build"/bin/*; do
  name=$(basename "$program")
  [ "$name" = radar-bench ] && continue
  [ -x "$prefix/bin/$name" ] || fail "$name is built but not installed (add an install() rule with a COMPONENT)"
  page="$prefix/share/man/man1/$name.1.gz"
  if [ -z "$manPrograms" ]; then
    continue # no help2man on this machine
  fi
  [ -s "$page" ] || fail "$name has no man page (add it to RADAR_MAN_PAGES in packaging/manpages.cmake)"
  text=$(zcat "$page")
  for option in $(QT_QPA_PLATFORM=offscreen "$program" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
    # help2man escapes hyphens (\-\-token\-file), except in the usage line it sets in italics.
    grep -qF -e "${option//-/\\-}" -e "$option" <<<"$text" || fail "man page of $name lacks $option"
  done
done

share="$prefix/share"
[ -s "$share/radar-workbench/scenes/default.json" ] || fail "scenes not installed"
if [ -x "$prefix/bin/radar-workbench" ]; then
  for f in applications/org.radarworkbench.Workbench.desktop metainfo/org.radarworkbench.Workbench.metainfo.xml \
    icons/hicolor/scalable/apps/radar-workbench.svg doc/radar-workbench/user-guide.md doc/radar-workbench/images/workbench-main-en.png; do
    [ -s "$share/$f" ] || fail "$f not installed"
  done
fi
[ ! -e "$prefix/lib/systemd" ] && [ ! -e "$prefix/etc" ] || fail "the service's files belong to the server package only"

# The installed server's default scene is the installed copy: rename it and ask for its name.
sed -i 's/"name": *"[^"]*"/"name": "installed-copy"/' "$share/radar-workbench/scenes/default.json"
grep -q '"installed-copy"' "$share/radar-workbench/scenes/default.json" || fail "could not mark the installed scene"
"$prefix/bin/lambda-radard" --listen 127.0.0.1:0 --quiet > "$prefix/server.out" &
pid=$!
port=
for _ in $(seq 100); do
  port=$(sed -n 's/^listening on 127.0.0.1:\([0-9]*\)$/\1/p' "$prefix/server.out")
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || fail "the installed lambda-radard did not start"
exec 3<>"/dev/tcp/127.0.0.1/$port"
printf 'SIM:SCEN?\n' >&3
IFS= read -r -t 10 answer <&3 || fail "no answer to SIM:SCEN?"
exec 3>&-
answer=${answer%$'\r'}
[ "$answer" = installed-copy ] || fail "the installed server's scene is \"$answer\", not the installed default.json"
echo "install_test: $(ls "$prefix/bin" | wc -l) programs, man pages, resources; the installed server uses the installed scene"
