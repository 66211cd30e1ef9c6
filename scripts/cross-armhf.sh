#!/usr/bin/env bash
# Cross-builds the server and the command-line tools for the Lambda module (Debian armhf: the
# IGEPv2's ARM Cortex-A8) into build-armhf/, with Debian's multiarch cross toolchain, and
# optionally runs the test suites under qemu-arm. Installs what is missing (root or sudo), like
# scripts/install-deps.sh. Not part of the default test run.
#   scripts/cross-armhf.sh            install, configure, build the programs and the test suites
#   scripts/cross-armhf.sh --test     ... then run the core, sim, recording, mapping and driver
#                                     suites under qemu-arm, timed
#   scripts/cross-armhf.sh --bench    ... then build radar-bench too
#   scripts/cross-armhf.sh --programs only the programs and their man pages (scripts/package.sh)
#   scripts/cross-armhf.sh --measure  (with --bench) the IF pipeline and the server's frame rate
#                                     under qemu-arm against the x86 build's radar-bench
#                                     (X86_BUILD, default build), in the same run
# BUILD_DIR (default build-armhf) and JOBS (default 2) may be set in the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build-armhf}
jobs=${JOBS:-2}
runTests=0 bench=OFF programsOnly=0 measure=0
for a in "$@"; do
  case "$a" in
    --test) runTests=1 ;;
    --bench) bench=ON ;;
    --programs) programsOnly=1 ;;
    --measure) measure=1 bench=ON ;;
    *) echo "cross-armhf: unknown option \"$a\"; use --test, --bench, --measure or --programs" >&2; exit 2 ;;
  esac
done

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "cross-armhf: needs root or sudo to install packages" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

# The host's tools, the armhf libraries the non-Qt targets link, and the emulator. HDF5's armhf
# -dev package cannot sit beside the host's (its headers differ per architecture), so only its
# runtime is installed and the headers are unpacked into the build folder below.
host=(crossbuild-essential-armhf qemu-user cmake pkg-config help2man libeigen3-dev nlohmann-json3-dev)
target=(libfftw3-dev:armhf libsqlite3-dev:armhf zlib1g-dev:armhf libpng-dev:armhf libgtest-dev:armhf libgmock-dev:armhf libhdf5-103-1:armhf)
[ "$bench" = ON ] && target+=(libbenchmark-dev:armhf)
if ! dpkg --print-foreign-architectures | grep -qx armhf; then
  echo "cross-armhf: adding the armhf architecture to dpkg"
  "${sudo_cmd[@]}" dpkg --add-architecture armhf
  needUpdate=1
fi
missing=()
for p in "${host[@]}" "${target[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ] || [ "${needUpdate:-0}" = 1 ]; then
  echo "cross-armhf: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# HDF5's armhf headers, unpacked (not installed) from Debian's own package; the host's h5cc
# would describe the host's HDF5, so FindHDF5 gets the paths directly (h5cc: /bin/false).
hdf5=$build/hdf5-armhf
if [ ! -f "$hdf5/usr/include/hdf5/serial/H5pubconf.h" ]; then
  mkdir -p "$build/debs"
  (cd "$build/debs" && apt-get download -q -o APT::Sandbox::User=root libhdf5-dev:armhf)
  dpkg-deb -x "$build"/debs/libhdf5-dev_*_armhf.deb "$hdf5"
fi
hdf5Lib=$(ls /usr/lib/arm-linux-gnueabihf/libhdf5_serial.so.[0-9]* | head -1)

export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/toolchain-armhf.cmake" -DCMAKE_BUILD_TYPE=Release \
  -DRADAR_BUILD_GUI=OFF -DRADAR_BUILD_BENCH="$bench" "${launcher[@]}" \
  -DHDF5_C_COMPILER_EXECUTABLE=/bin/false -DHDF5_C_INCLUDE_DIR="$PWD/$hdf5/usr/include/hdf5/serial" \
  -DHDF5_C_LIBRARY_hdf5="$hdf5Lib" -DHDF5_hdf5_LIBRARY_RELEASE="$hdf5Lib" \
  -DHDF5_C_LIBRARIES="$hdf5Lib" -DHDF5_INCLUDE_DIRS="$PWD/$hdf5/usr/include/hdf5/serial"

suites=(core_tests sim_tests recording_tests mapping_tests driver_tests)
targets=(lambda-radard radar-record radar-export radar-map manpages debian-changelog)
[ "$programsOnly" = 0 ] && targets+=("${suites[@]}")
[ "$bench" = ON ] && targets+=(radar-bench)
cmake --build "$build" -j"$jobs" --target "${targets[@]}"
for p in lambda-radard radar-record radar-export radar-map; do
  file "$build/bin/$p" | grep -q "ARM, EABI5" || { echo "cross-armhf: $build/bin/$p is not an armhf program" >&2; exit 1; }
done
echo "cross-armhf: built $build/bin/{lambda-radard,radar-record,radar-export,radar-map} for armhf"

if [ "$measure" = 1 ]; then
  x86=${X86_BUILD:-build}/bin/radar-bench
  [ -x "$x86" ] || { echo "cross-armhf: --measure needs the x86 $x86 (RADAR_BUILD_BENCH=ON)" >&2; exit 1; }
  filter='BM_FftwExecute/(288|2304)$|BM_IfPipeline/(288|2304)$|BM_DriverPipelinedFetch'
  # x86, ARM, x86, ARM: drifts of a busy machine touch both alike; each figure the best of two.
  for round in 1 2; do
    "$x86" --benchmark_filter="$filter" --benchmark_format=json > "$build/measure-x86-$round.json"
    qemu-arm "$build/bin/radar-bench" --benchmark_filter="$filter" \
      --benchmark_format=json > "$build/measure-armhf-$round.json"
  done
  python3 - "$build" <<'PY'
import json, sys
build = sys.argv[1]
def best(kind, name, key):
    values = []
    for r in (1, 2):
        for b in json.load(open(f"{build}/measure-{kind}-{r}.json"))["benchmarks"]:
            if b["name"].startswith(name):
                values.append(b[key])
    return max(values)
rows = [("bare FFT, 288 samples (per s)", "BM_FftwExecute/288", "items_per_second"),
        ("bare FFT, 2304 samples (per s)", "BM_FftwExecute/2304", "items_per_second"),
        ("IF pipeline + detection, 288 samples (frames/s)", "BM_IfPipeline/288", "items_per_second"),
        ("IF pipeline + detection, 2304 samples (frames/s)", "BM_IfPipeline/2304", "items_per_second"),
        ("server, sim --fast, pipelined FETC:IF? (frames/s)", "BM_DriverPipelinedFetch", "frames_per_s")]
for label, name, key in rows:
    x, a = best("x86", name, key), best("armhf", name, key)
    print(f"cross-armhf: {label}: x86 {x:,.0f}, armhf under qemu {a:,.0f}, ratio x86/armhf {x / a:.1f}")
PY
fi

if [ "$runTests" = 1 ]; then
  # binfmt_misc is often missing in containers: run each suite through qemu-arm explicitly (no
  # -L: the multiarch libc6:armhf; the cross toolchain's copy crashes threaded programs).
  status=0
  if [ ! -e /proc/sys/fs/binfmt_misc/qemu-arm ]; then
    echo "cross-armhf: note: no binfmt_misc entry for ARM here, so the tests that start the armhf programs" \
      "themselves (radar-record, radar-export, radar-map, lambda-radard as child processes) fail with" \
      "exit status 126 (Exec format error); on a host with binfmt_misc and qemu-user-static they run"
  fi
  for s in "${suites[@]}"; do
    start=$(date +%s)
    if qemu-arm "$build/tests/$s" --gtest_brief=1 > "$build/$s.qemu.log" 2>&1; then
      result=passed
    else
      result=FAILED
      status=1
    fi
    echo "cross-armhf: $s $result under qemu-arm in $(( $(date +%s) - start )) s ($(grep -c '^\[  FAILED  \]' "$build/$s.qemu.log" || true) failed lines," \
      "$(grep -c 'Exec format error\|Which is: 126' "$build/$s.qemu.log" || true) lines of exec failures; log $build/$s.qemu.log)"
  done
  exit $status
fi
