#!/usr/bin/env bash
# systemd-analyze verify on lambda-radard.service as the package lays it out: a scratch root with
# the machine's own units (for the targets it names), the unit and its start script in place.
# Usage: verify_unit.sh PACKAGING_DIR [STAGED_TREE]   (STAGED_TREE: an unpacked package)
set -euo pipefail
src=$1 staged=${2:-}
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/lib/systemd/system" "$root/usr/lib/lambda-radard" "$root/usr/bin"
cp -a /lib/systemd/system/. "$root/lib/systemd/system/"
if [ -n "$staged" ]; then
  cp -a "$staged/." "$root/"
else
  cp "$src/lambda-radard.service" "$root/lib/systemd/system/"
  install -m 755 "$src/lambda-radard-service" "$root/usr/lib/lambda-radard/"
fi
systemd-analyze verify --man=no --root="$root" "$root/lib/systemd/system/lambda-radard.service"
echo "verify_unit: lambda-radard.service verifies"
