#!/usr/bin/env bash
# Installs the Debian 12 packages the workbench needs, only those that are missing (clang and
# its runtime only build the protocol fuzzer that the tests run; help2man makes the man pages,
# desktop-file-utils and appstream check the desktop files: packaging/; the Python packages
# run examples/python/).
# Idempotent: a second run installs nothing. Needs root or sudo when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-tools-dev qt6-l10n-tools qt6-tools-dev-tools
  libqcustomplot-dev libfftw3-dev libeigen3-dev nlohmann-json3-dev libsqlite3-dev libhdf5-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth
  clang libclang-rt-14-dev
  locales
  help2man desktop-file-utils appstream
  python3-pyvisa-py python3-numpy python3-matplotlib python3-h5py
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# The tests check that numbers are read and written the same under a Czech locale (decimal
# comma), so that locale must exist; Debian ships it as source data for localedef.
ensure_czech_locale() {
  if locale -a 2>/dev/null | grep -qix 'cs_CZ.utf8'; then
    return 0
  fi
  echo "install-deps: generating the cs_CZ.UTF-8 locale (used by the locale tests)"
  "${sudo_cmd[@]}" localedef -i cs_CZ -f UTF-8 cs_CZ.UTF-8
}

sudo_cmd=()
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1; then
  sudo_cmd=(sudo)
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages already installed"
  ensure_czech_locale
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "install-deps: missing packages (${missing[*]}) and not root; run as root or install sudo" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
ensure_czech_locale
