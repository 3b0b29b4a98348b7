#!/usr/bin/env bash
# Sets everything up from nothing and launches the viewer on its built-in demo stream.
# Extra arguments go to mocap-viewer (e.g. --headless --screenshot demo.png).
set -euo pipefail
cd "$(dirname "$0")/.."
third_party/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec build/release/app/mocap-viewer --demo "$@"
