#!/usr/bin/env bash
# Connection settings persist across runs of the real window (under Xvfb): a --connect run
# saves its host and port; a plain start restores them, connects to them at once (the
# sender logs the new client) and saves them unchanged; a --demo run never saves its random
# port. Usage: connection_settings_test.sh MOCAP_VIEWER MOCAP_STREAM_SIM CLIP OUTPUT_DIR
set -euo pipefail
viewer=$1 sim=$2 clip=$3 out=$4
command -v xvfb-run > /dev/null || { echo "FAIL: xvfb-run is not installed"; exit 1; }
dir=$(mktemp -d "$out/connection-settings.XXXXXX")
ini=$dir/settings.ini
"$sim" "$clip" --port 0 --loop > "$dir/sim.log" 2>&1 &
sim_pid=$!
trap 'kill $sim_pid 2> /dev/null || true' EXIT
for _ in $(seq 50); do grep -q '^port ' "$dir/sim.log" && break; sleep 0.1; done
port=$(sed -n 's/^port //p' "$dir/sim.log")
[ -n "$port" ] || { echo "FAIL: the sender printed no port"; cat "$dir/sim.log"; exit 1; }
window() { ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0 timeout 60 xvfb-run -a -s '-screen 0 800x600x24' "$viewer" --config "$ini" --size 800x600 "$@"; }
saved_port() { sed -n 's/^port *= *//p' "$ini"; }

window --connect "127.0.0.1:$port" --duration 2 > "$dir/run1.log" 2>&1
[ "$(saved_port)" = "$port" ] || { echo "FAIL: run 1 saved port '$(saved_port)', want $port"; exit 1; }
clients_before=$(grep -c . "$dir/sim.log")
window --duration 3 > "$dir/run2.log" 2>&1
[ "$(saved_port)" = "$port" ] || { echo "FAIL: a plain start saved port '$(saved_port)', want $port"; exit 1; }
clients_after=$(grep -c . "$dir/sim.log")
[ "$clients_after" -gt "$clients_before" ] || { echo "FAIL: a plain start did not connect to the saved $port"; cat "$dir/sim.log"; exit 1; }
window --demo --duration 2 > "$dir/run3.log" 2>&1
[ "$(saved_port)" = "$port" ] || { echo "FAIL: --demo saved port '$(saved_port)', want $port"; exit 1; }
echo "sender log:"; cat "$dir/sim.log"
echo "PASS: the real endpoint persists, is connected on start, and --demo leaves it"
