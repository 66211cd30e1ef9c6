#!/usr/bin/env bash
# Sanitizer runs (slow, so not part of scripts/test.sh): builds the core, sim, recording, mapping and driver test suites with ASan+UBSan (build-asan) and TSan (build-tsan), runs them, stops at the first report.
# Usage: scripts/sanitize.sh [address] [thread]   (both when none is given)
#        SANITIZE_SUITES="driver_tests" SANITIZE_FILTER="Server*" scripts/sanitize.sh thread
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=$(nproc 2>/dev/null || echo 2)
modes=("$@")
[ ${#modes[@]} -eq 0 ] && modes=(address thread)
read -r -a suites <<< "${SANITIZE_SUITES:-core_tests sim_tests recording_tests mapping_tests driver_tests}"
filter=${SANITIZE_FILTER:-*}

launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

# halt_on_error everywhere: the first report fails the run, with its stack, instead of scrolling by.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# The suppressions file holds only races inside third-party code, each with its reason.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4:suppressions=$root/scripts/tsan.supp"

# TSan's shadow memory needs a fixed address layout; kernels with high mmap randomisation
# (vm.mmap_rnd_bits > 28 on x86-64) make every TSan program die at start with "unexpected memory
# mapping". Running with ASLR off (setarch -R) is the usual cure; children inherit it.
runner() {
  local mode=$1 binary=$2
  if [ "$mode" = thread ] && ! "$binary" --gtest_list_tests > /dev/null 2>&1; then
    echo "setarch $(uname -m) -R"
  fi
}

failed=()
for mode in "${modes[@]}"; do
  case $mode in
    address) dir=build-asan ;;
    thread) dir=build-tsan ;;
    *) echo "sanitize.sh: unknown mode '$mode'; use address or thread" >&2; exit 2 ;;
  esac
  echo "== $mode: configure and build $dir"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DRADAR_SANITIZE="$mode" -DRADAR_BUILD_GUI=OFF \
    -DRADAR_BUILD_BENCH=OFF "${launcher[@]}" > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
  cmake --build "$dir" --target "${suites[@]}" lambda-radard -j"$jobs" >> "$dir.log" 2>&1 || { tail -50 "$dir.log"; exit 1; }
  for suite in "${suites[@]}"; do
    binary=$dir/tests/$suite
    read -r -a prefix <<< "$(runner "$mode" "$binary")"
    echo "== $mode: $suite ${prefix[*]}"
    if ! "${prefix[@]}" "$binary" --gtest_filter="$filter" > "$dir/$suite.log" 2>&1; then
      grep -E -A40 "ERROR: |WARNING: ThreadSanitizer|runtime error|\[  FAILED  \]" "$dir/$suite.log" | head -120
      failed+=("$mode:$suite (log: $dir/$suite.log)")
    else
      tail -1 "$dir/$suite.log"
    fi
  done
done

if [ ${#failed[@]} -gt 0 ]; then
  printf 'sanitize.sh: FAILED %s\n' "${failed[@]}"
  exit 1
fi
echo "sanitize.sh: all suites clean under: ${modes[*]}"
