#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, and start the
# workbench on its built-in simulated radar. Arguments go to radar-workbench.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
if [ -x build/bin/radar-workbench ]; then
  exec build/bin/radar-workbench "$@"
fi
# Until the GUI is built, serve the simulated radar so clients can connect.
echo "run: radar-workbench is not built yet; starting the simulated radar server instead" >&2
exec build/bin/lambda-radard --backend sim "$@"
