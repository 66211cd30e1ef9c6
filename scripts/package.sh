#!/usr/bin/env bash
# Builds the Debian packages into dist/ with CPack (cmake/RadarPackaging.cmake), dependencies
# from what the binaries link (dpkg-shlibdeps); lintian checks each where it is installed. Not part
# of the default test run; scripts/check-packages.sh installs them on a clean Debian 12.
#   scripts/package.sh           dist/radar-workbench_<version>_<arch>.deb: workbench and every tool
#   scripts/package.sh --armhf   dist/lambda-radard_<version>_armhf.deb: the module's server, tools
#                                and systemd service (cross build: scripts/cross-armhf.sh)
#   scripts/package.sh --all     both
#   --check                      also install the desktop package with apt, run
#                                /usr/bin/radar-workbench --version, and remove it again (changes
#                                this machine: for a scratch machine or a container)
# BUILD_DIR (default build-deb) is the desktop package's build; the module's is build-armhf.
set -euo pipefail
cd "$(dirname "$0")/.."
desktop=1 module=0 check=0
for a in "$@"; do
  case "$a" in
    --armhf) desktop=0 module=1 ;;
    --all) desktop=1 module=1 ;;
    --check) check=1 ;;
    *) echo "package: unknown option \"$a\"; use --armhf, --all and/or --check" >&2; exit 2 ;;
  esac
done
build=${BUILD_DIR:-build-deb}
jobs=$(nproc 2>/dev/null || echo 2)
mkdir -p dist

sudo_cmd=()
[ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1 && sudo_cmd=(sudo)
# dpkg-shlibdeps (dpkg-dev), the man pages, the validators, and systemd-analyze for the unit.
tools=(dpkg-dev file help2man desktop-file-utils appstream systemd)
missing=()
for p in "${tools[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "package: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

desktop-file-validate packaging/org.radarworkbench.Workbench.desktop
appstreamcli validate --no-net packaging/org.radarworkbench.Workbench.metainfo.xml

# Makes the package of BUILD_DIR and copies it to dist/; prints its path.
make_package() {
  local dir=$1
  rm -rf "$dir/cpack"
  (cd "$dir" && cpack -G DEB -B "$PWD/cpack" > cpack.log 2>&1) || { cat "$dir/cpack.log" >&2; exit 1; }
  local deb
  deb=$(ls "$dir"/cpack/*.deb)
  cp "$deb" dist/
  # Debian's own checks, where installed: an error fails the build, warnings are shown.
  if command -v lintian >/dev/null 2>&1; then
    lintian --fail-on error "dist/$(basename "$deb")" >&2 || { echo "package: lintian found errors" >&2; exit 1; }
  fi
  echo "dist/$(basename "$deb")"
}

if [ "$desktop" = 1 ]; then
  bash scripts/install-deps.sh
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr -DRADAR_PACKAGE=workbench \
    -DRADAR_BUILD_TESTS=OFF -DRADAR_BUILD_BENCH=OFF > "$build.log" 2>&1 || { cat "$build.log"; exit 1; }
  cmake --build "$build" -j"$jobs" >> "$build.log" 2>&1 || { tail -50 "$build.log"; exit 1; }
  deb=$(make_package "$build")
  echo "package: $deb"
  dpkg-deb --field "$deb" Package Version Architecture Depends
  if [ "$check" = 1 ]; then
    export DEBIAN_FRONTEND=noninteractive
    "${sudo_cmd[@]}" apt-get install -y -q "./$deb"
    files=$(dpkg -L radar-workbench | while read -r f; do [ -f "$f" ] && echo "$f"; done)
    /usr/bin/radar-workbench --version
    man -w radar-workbench >/dev/null
    "${sudo_cmd[@]}" apt-get remove -y -q radar-workbench
    left=$(for f in $files; do [ -e "$f" ] && echo "$f"; done)
    [ -z "$left" ] || { echo "package: apt remove left $left" >&2; exit 1; }
    echo "package: installed, ran /usr/bin/radar-workbench --version, removed cleanly"
  fi
fi

if [ "$module" = 1 ]; then
  bash scripts/cross-armhf.sh --programs
  # cross-armhf.sh built what the package holds: cpack must not build the test suites too.
  cmake build-armhf -DCMAKE_INSTALL_PREFIX=/usr -DRADAR_PACKAGE=server -DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON \
    > build-armhf.package.log 2>&1 ||
    { cat build-armhf.package.log; exit 1; }
  # dpkg-shlibdeps reads the target's architecture from the environment (objdump, shlibs).
  deb=$(DEB_HOST_ARCH=armhf DEB_HOST_GNU_TYPE=arm-linux-gnueabihf DEB_HOST_MULTIARCH=arm-linux-gnueabihf \
    make_package build-armhf)
  echo "package: $deb"
  dpkg-deb --field "$deb" Package Version Architecture Depends
  staged=$(mktemp -d)
  dpkg-deb -x "$deb" "$staged"
  bash packaging/tests/verify_unit.sh packaging "$staged"
  rm -rf "$staged"
fi
