#!/usr/bin/env bash
# Runs every example against a real lambda-radard (sim, the lab-reflector scene: a corner
# reflector 3 m ahead, a brick wall at 12 m: the scripts look up to 6 m) and checks what each prints. Usage: examples_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
here=$src/examples/python
# Debian's python3 (the packages of scripts/install-deps.sh), even where another python3 comes
# first on PATH.
py=
for candidate in /usr/bin/python3 python3; do
  if "$candidate" -c "import pyvisa, pyvisa_py, numpy, matplotlib, h5py" 2>/dev/null; then
    py=$candidate
    break
  fi
done
[ -n "$py" ] || { echo "examples_test: python3-pyvisa-py, -numpy, -matplotlib or -h5py missing: skipped"; exit 77; }
tmp=$(mktemp -d)
server= recorder=
cleanup() {
  for p in $recorder $server; do kill "$p" 2>/dev/null && wait "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "examples_test: $*" >&2; exit 1; }
# between VALUE LOW HIGH: LOW <= VALUE <= HIGH
between() { awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v >= lo && v <= hi) }'; }

"$build/bin/lambda-radard" --scene "$src/resources/scenes/lab-reflector.json" --listen 127.0.0.1:0 --quiet > "$tmp/server.out" &
server=$!
port=
for _ in $(seq 100); do
  port=$(sed -n 's/^listening on 127.0.0.1:\([0-9]*\)$/\1/p' "$tmp/server.out")
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || fail "lambda-radard did not start"
address=127.0.0.1:$port

# 1. Connect, configure, fetch IF frames, plot the range profile: the reflector at 3 m.
out=$(cd "$here" && "$py" range_profile.py --connect "$address" --frames 20 --max-range 6 --plot "$tmp/profile.png")
echo "$out"
grep -q "^connected to .*,.*,.*," <<<"$out" || fail "range_profile.py printed no identity: $out"
peak=$(sed -n 's/^strongest echo at \([0-9.]*\) m.*/\1/p' <<<"$out")
between "$peak" 2.8 3.2 || fail "range_profile.py: strongest echo at $peak m, the reflector is at 3 m"
[ -s "$tmp/profile.png" ] || fail "range_profile.py wrote no plot"

# 2. The range-accuracy experiment: step the sensor while radar-record records, then the image.
"$build/bin/radar-record" --connect "$address" --out "$tmp/run.radrec" --quiet > "$tmp/record.out" 2>&1 &
recorder=$!
sleep 1
out=$(cd "$here" && "$py" range_sweep.py --connect "$address" --reflector 3.0,0.0,1.3 --from 2.5 --to 0.5 --step 0.1 --dwell 0.3)
echo "$out"
grep -q "^swept 21 distances" <<<"$out" || fail "range_sweep.py: $out"
kill -INT "$recorder"
wait "$recorder" || fail "radar-record failed: $(cat "$tmp/record.out")"
recorder=
out=$(cd "$here" && "$py" response_image.py "$tmp/run.radrec" --reflector-x 3.0 --max-range 6 --out "$tmp/fig-6-5.png")
echo "$out" | tail -4
summary=$(grep "^distances" <<<"$out") || fail "response_image.py printed no summary"
[ "$(sed -n 's/^distances \([0-9]*\),.*/\1/p' <<<"$summary")" -ge 21 ] || fail "response_image.py: $summary (21 distances swept)"
mean=$(sed -n 's/.*error mean \([-+0-9.]*\) m.*/\1/p' <<<"$summary")
std=$(sed -n 's/.*std \([0-9.]*\) m.*/\1/p' <<<"$summary")
between "$mean" -0.1 0.1 || fail "response_image.py: mean error $mean m"
between "$std" 0 0.2 || fail "response_image.py: error std $std m (the thesis' sensor: 0.194 m)"
[ -s "$tmp/fig-6-5.png" ] || fail "response_image.py wrote no image"

# 3. The HDF5 export read with h5py.
"$build/bin/radar-export" --recording "$tmp/run.radrec" --format hdf5 --out "$tmp/run.h5" > /dev/null
out=$(cd "$here" && "$py" read_hdf5.py "$tmp/run.h5")
echo "$out"
frames=$(sed -n 's/^if_288: \([0-9]*\) frames x 288 samples.*/\1/p' <<<"$out")
[ -n "$frames" ] && [ "$frames" -gt 100 ] || fail "read_hdf5.py: $out"
poses=$(sed -n 's/^poses known for \([0-9]*\) frames/\1/p' <<<"$out")
[ "$poses" -gt 100 ] || fail "read_hdf5.py: poses for $poses frames"
echo "examples_test: all examples ran and printed what they should"
