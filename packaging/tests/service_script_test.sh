#!/usr/bin/env bash
# The service's start script turns /etc/default/lambda-radard into lambda-radard's options, and
# the real server refuses an open address without a token in one line.
# Usage: service_script_test.sh PACKAGING_DIR LAMBDA_RADARD
set -euo pipefail
src=$1 server=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "service_script_test: $*" >&2; exit 1; }
printf '#!/bin/sh\nfor a in "$@"; do echo "$a"; done\n' > "$tmp/args"
chmod +x "$tmp/args"

# The shipped defaults, read the way systemd's EnvironmentFile reads them.
got=$(env -i PATH="$PATH" LAMBDA_RADARD="$tmp/args" sh -c "set -a; . '$src/lambda-radard.default'; exec '$src/lambda-radard-service'" | tr '\n' ' ')
want="--require-token-off-loopback --listen 127.0.0.1:5025 --backend spidev --spi-device /dev/spidev1.0 --token-file /etc/lambda-radard/token "
[ "$got" = "$want" ] || fail "defaults gave \"$got\", expected \"$want\""

# No token file, the simulator, extra options split at white space.
got=$(env -i PATH="$PATH" LAMBDA_RADARD="$tmp/args" LISTEN=0.0.0.0:5025 BACKEND=sim TOKEN_FILE= SPI_DEVICE=/dev/spidev1.0 \
  EXTRA_OPTS="--quiet --fast" "$src/lambda-radard-service" | tr '\n' ' ')
want="--require-token-off-loopback --listen 0.0.0.0:5025 --backend sim --quiet --fast "
[ "$got" = "$want" ] || fail "sim without token gave \"$got\", expected \"$want\""

# The real server: open address, no token: exit 2 and one line naming the way out.
set +e
out=$(env -i PATH="$PATH" LAMBDA_RADARD="$server" LISTEN=0.0.0.0:0 BACKEND=sim TOKEN_FILE= "$src/lambda-radard-service" 2>&1)
rc=$?
set -e
[ "$rc" = 2 ] || fail "open address without a token: exit $rc, expected 2 ($out)"
[ "$(printf '%s\n' "$out" | wc -l)" = 1 ] || fail "expected one line, got: $out"
case "$out" in
  "lambda-radard: refusing to listen on 0.0.0.0:0 without a token"*) ;;
  *) fail "unexpected refusal line: $out" ;;
esac
echo "service_script_test: defaults, options and the refusal as expected"
