#!/usr/bin/env bash
# Installs the Debian packages of dist/ on a clean Debian 12 (a debootstrap minbase chroot) the
# way a user would, and checks that they work and remove cleanly. Slow (downloads Debian's base
# system and the packages' dependencies) and changes nothing on this machine but CHECK_ROOT: not
# part of the test run; run it after scripts/package.sh. Needs root, debootstrap and network.
#   scripts/check-packages.sh            both packages found in dist/
#   scripts/check-packages.sh --desktop  only dist/radar-workbench_*_amd64.deb
#   scripts/check-packages.sh --module   only dist/lambda-radard_*_armhf.deb
# CHECK_ROOT (default /var/tmp/radar-check-packages) holds the chroots, outside the repository;
# the pristine base is made once and copied for every check, so each starts from a clean system.
#
# radar-workbench: `apt install ./<deb>` in a bookworm amd64 chroot; the programs run from
# /usr/bin; `apt remove` leaves none of its files; `apt purge` + `apt autoremove` give back the
# clean system's package list (so apt pulled in only what the package's Depends name).
# lambda-radard: the armhf package in the same kind of chroot with armhf added as a foreign
# architecture (multiarch: apt resolves its Depends from bookworm's armhf libraries), because
# an armhf chroot needs binfmt_misc to run its maintainer scripts, which containers often lack.
# Its maintainer scripts are shell, so they run as on the module: system user, token (mode, owner),
# /etc/default; its programs run under qemu-arm-static; remove and purge are checked likewise.
set -euo pipefail
cd "$(dirname "$0")/.."
desktop=1 module=1
for a in "$@"; do
  case "$a" in
    --desktop) module=0 ;;
    --module) desktop=0 ;;
    *) echo "check-packages: unknown option \"$a\"; use --desktop or --module" >&2; exit 2 ;;
  esac
done
[ "$(id -u)" -eq 0 ] || { echo "check-packages: needs root (debootstrap, chroot)" >&2; exit 1; }
root=${CHECK_ROOT:-/var/tmp/radar-check-packages}
case "$(realpath -m "$root")/" in
  "$PWD"/*) echo "check-packages: CHECK_ROOT must be outside the repository" >&2; exit 2 ;;
esac
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}

need=(debootstrap)
[ "$module" = 1 ] && need+=(qemu-user-static)
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "check-packages: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

findDeb() {
  local found
  found=$(ls dist/$1 2>/dev/null | sort -V | tail -1)
  [ -n "$found" ] || { echo "check-packages: no dist/$1; run scripts/package.sh first" >&2; exit 1; }
  echo "$found"
}

base=$root/base-bookworm-amd64
if [ ! -f "$base/.complete" ]; then
  echo "check-packages: debootstrap bookworm (minbase) into $base"
  rm -rf "$base"
  mkdir -p "$root"
  debootstrap --variant=minbase bookworm "$base" "$mirror" > "$root/debootstrap.log" 2>&1 ||
    { tail -20 "$root/debootstrap.log"; exit 1; }
  touch "$base/.complete"
fi

chr=""
cleanup() {
  if [ -n "$chr" ]; then
    umount "$chr/proc" 2>/dev/null || true
    umount "$chr/dev" 2>/dev/null || true
  fi
}
trap cleanup EXIT

# A fresh copy of the clean base; prints nothing, sets chr.
freshChroot() {
  cleanup
  chr=$root/$1
  rm -rf "$chr"
  cp -a "$base" "$chr"
  cp /etc/resolv.conf "$chr/etc/resolv.conf"
  mount -t proc proc "$chr/proc"
  mount --bind /dev "$chr/dev"
}
inRoot() { chroot "$chr" env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin DEBIAN_FRONTEND=noninteractive LC_ALL=C.UTF-8 "$@"; }
packages() { inRoot dpkg-query -W -f='${db:Status-Abbrev} ${binary:Package}\n' | awk '$1 == "ii" { print $2 }' | sort; }
fail() { echo "check-packages: FAILED: $*" >&2; exit 1; }

# apt install ./DEB; lists what apt added; leaves the package's files in $root/files.
installDeb() {
  local deb=$1 name=$2
  cp "$deb" "$chr/tmp/"
  packages > "$root/before"
  inRoot apt-get install -y -q --no-install-recommends "/tmp/$(basename "$deb")" > "$root/$name.install.log" 2>&1 ||
    { tail -30 "$root/$name.install.log"; fail "apt install ./$(basename "$deb")"; }
  packages > "$root/after"
  echo "check-packages: apt install ./$(basename "$deb") added $(comm -13 "$root/before" "$root/after" | wc -l) packages" \
    "(list: $root/$name.added)"
  comm -13 "$root/before" "$root/after" > "$root/$name.added"
  inRoot dpkg -L "$name" | while read -r f; do [ -d "$chr$f" ] || echo "$f"; done > "$root/files"
}

# apt remove: no file of the package is left but its conffiles; purge + autoremove: back to base.
removeDeb() {
  local name=$1 conffiles=${2:-}
  inRoot apt-get remove -y -q "$name" > "$root/$name.remove.log" 2>&1 || { cat "$root/$name.remove.log"; fail "apt remove $name"; }
  local left
  left=$(while read -r f; do [ -e "$chr$f" ] && echo "$f"; done < "$root/files" | grep -vxF -e "${conffiles:-/nonexistent}" || true)
  [ -z "$left" ] || fail "apt remove $name left: $left"
  # dpkg, not apt: apt no longer knows a removed local .deb without conffiles.
  inRoot dpkg --purge "$name" > /dev/null 2>&1 || fail "dpkg --purge $name"
  inRoot apt-get autoremove --purge -y -q > /dev/null 2>&1 || fail "apt autoremove"
  packages > "$root/removed"
  comm -3 "$root/before" "$root/removed" > "$root/differ"
  # apt never autoremoves a Protected package (bookworm's libgcc-s1, here the foreign armhf one
  # the package pulled in) nor what it depends on or recommends: those may stay, nothing else.
  local kept="" p
  for p in $(comm -13 "$root/before" "$root/removed"); do
    [ "$(inRoot dpkg-query -W -f='${Protected}' "$p")" = yes ] && kept="$kept $p"
  done
  if [ -n "$kept" ]; then
    inRoot apt-cache depends --recurse --installed --no-suggests --no-conflicts --no-breaks \
      --no-replaces --no-enhances $kept | grep -v '^ ' | sed 's/:.*$//' | sort -u > "$root/kept"
    grep -v -x -F -f "$root/kept" <(sed 's/^\t*//; s/:.*$//' "$root/differ") > "$root/differ.rest" || true
    mv "$root/differ.rest" "$root/differ"
  fi
  [ ! -s "$root/differ" ] ||
    fail "after purge and autoremove the package list differs from the clean system's: $(tr '\n' ' ' < "$root/differ")"
  echo "check-packages: apt remove $name left none of its $(wc -l < "$root/files") files${conffiles:+ but its conffiles};" \
    "purge + autoremove restored the clean system's package list${kept:+ (apt keeps the Protected$kept and its dependencies)}"
}

# The installed server (default scene from /usr/share/radar-workbench/scenes) serves the
# installed radar-record 5 frames over loopback. RUN: how to start an armhf program, or "".
serveAndRecord() {
  local run=$1 port=$((20000 + RANDOM % 20000))
  # chroot itself in the background (not inRoot, a function: $! would be a subshell and the
  # kill below would miss the server).
  chroot "$chr" env -i PATH=/usr/bin:/bin $run /usr/bin/lambda-radard --backend sim --listen 127.0.0.1:$port \
    > "$root/server.log" 2>&1 &
  local server=$!
  for _ in $(seq 100); do grep -q "listening" "$root/server.log" && break; sleep 0.2; done
  if ! inRoot $run /usr/bin/radar-record --connect 127.0.0.1:$port --out /tmp/check.radrec --frames 5 --quiet \
      > "$root/record.log" 2>&1; then
    kill "$server" 2>/dev/null || true
    fail "radar-record from lambda-radard: $(cat "$root/server.log" "$root/record.log")"
  fi
  kill "$server" 2>/dev/null || true
  wait "$server" 2>/dev/null || true
  [ -s "$chr/tmp/check.radrec" ] || fail "radar-record wrote no /tmp/check.radrec"
  rm -f "$chr/tmp/check.radrec"
  echo "check-packages: /usr/bin/lambda-radard (sim, default scene) served /usr/bin/radar-record 5 frames"
}

if [ "$desktop" = 1 ]; then
  deb=$(findDeb 'radar-workbench_*_amd64.deb')
  freshChroot check-desktop
  inRoot apt-get update -q > /dev/null
  installDeb "$deb" radar-workbench
  for p in radar-workbench lambda-radard radar-record radar-export radar-map; do
    grep -qx "/usr/bin/$p" "$root/files" || fail "/usr/bin/$p is not in the package"
    grep -qx "/usr/share/man/man1/$p.1.gz" "$root/files" || fail "no man page /usr/share/man/man1/$p.1.gz"
  done
  version=$(inRoot env QT_QPA_PLATFORM=offscreen /usr/bin/radar-workbench --version) || fail "/usr/bin/radar-workbench --version"
  echo "check-packages: /usr/bin/radar-workbench --version: $version"
  inRoot /usr/bin/lambda-radard --help > "$root/help.txt" 2>&1 || fail "/usr/bin/lambda-radard --help: $(cat "$root/help.txt")"
  echo "check-packages: /usr/bin/lambda-radard --help: $(head -1 "$root/help.txt")"
  for p in radar-record radar-export radar-map; do
    inRoot "/usr/bin/$p" --version > /dev/null 2>&1 || fail "/usr/bin/$p --version"
  done
  serveAndRecord ""
  removeDeb radar-workbench
fi

if [ "$module" = 1 ]; then
  deb=$(findDeb 'lambda-radard_*_armhf.deb')
  freshChroot check-module
  inRoot dpkg --add-architecture armhf
  inRoot apt-get update -q > /dev/null
  cp /usr/bin/qemu-arm-static "$chr/usr/local/bin/"
  installDeb "$deb" lambda-radard
  inRoot getent passwd lambda-radard > /dev/null || fail "postinst made no system user lambda-radard"
  perms=$(inRoot stat -c '%a %U:%G' /etc/lambda-radard/token) || fail "postinst made no /etc/lambda-radard/token"
  [ "$perms" = "400 lambda-radard:lambda-radard" ] || fail "token is $perms, not 400 lambda-radard:lambda-radard"
  [ "$(wc -c < "$chr/etc/lambda-radard/token")" -eq 65 ] || fail "token is not 32 random bytes as hex"
  grep -q '^LISTEN=127.0.0.1:5025' "$chr/etc/default/lambda-radard" || fail "/etc/default/lambda-radard listens off loopback"
  echo "check-packages: postinst made the user lambda-radard and /etc/lambda-radard/token ($perms)"
  inRoot /usr/local/bin/qemu-arm-static /usr/bin/lambda-radard --help > "$root/help.txt" 2>&1 ||
    fail "/usr/bin/lambda-radard --help under qemu-arm-static: $(cat "$root/help.txt")"
  echo "check-packages: /usr/bin/lambda-radard --help (armhf, qemu-arm-static): $(head -1 "$root/help.txt")"
  for p in radar-record radar-export radar-map; do
    inRoot /usr/local/bin/qemu-arm-static "/usr/bin/$p" --version > /dev/null 2>&1 || fail "/usr/bin/$p --version (armhf)"
  done
  serveAndRecord /usr/local/bin/qemu-arm-static
  # The service's start script refuses an open address without a token, as the unit runs it.
  printf '#!/bin/sh\nexec /usr/local/bin/qemu-arm-static /usr/bin/lambda-radard "$@"\n' > "$chr/usr/local/bin/lambda-radard-armhf"
  chmod 755 "$chr/usr/local/bin/lambda-radard-armhf"
  if inRoot env LISTEN=0.0.0.0:5025 BACKEND=sim TOKEN_FILE= LAMBDA_RADARD=/usr/local/bin/lambda-radard-armhf \
      /usr/lib/lambda-radard/lambda-radard-service > "$root/refuse.txt" 2>&1; then
    fail "the start script served 0.0.0.0 without a token"
  fi
  grep -q "refusing" "$root/refuse.txt" || fail "no refusal line: $(cat "$root/refuse.txt")"
  echo "check-packages: open address without a token: $(head -1 "$root/refuse.txt")"
  removeDeb lambda-radard /etc/default/lambda-radard
  [ ! -e "$chr/etc/lambda-radard" ] || fail "apt purge left /etc/lambda-radard"
  [ ! -e "$chr/etc/default/lambda-radard" ] || fail "apt purge left /etc/default/lambda-radard"
  echo "check-packages: apt purge lambda-radard removed the token and /etc/default/lambda-radard"
fi
echo "check-packages: all checks passed"
