#!/usr/bin/env bash
# Mutation proof: applies each deliberate defect of defects.py to a scratch copy of the
# committed tree (a detached git worktree under $MOCAP_MUTATION_DIR, default
# /tmp/mocap-mutations), builds only the test programs, runs the suite (soak left out,
# the stall and flood tests shortened) and prints a table: defect -> the tests that failed.
# A defect no test notices is a hole in the suite: the script then exits 1.
# Not for CI: it builds and runs the suite once per defect (ccache makes rebuilds short).
#   tests/mutations/run-mutations.sh [DEFECT...]     (default: every defect)
set -uo pipefail
cd "$(dirname "$0")/../.."
src=$(pwd)
scratch=${MOCAP_MUTATION_DIR:-/tmp/mocap-mutations}
jobs=${MOCAP_MUTATION_JOBS:-2}
targets=(mocap_unit_tests mocap_net_tests mocap_thread_tests mocap_golden_tests mocap-viewer
         mocap-stream-sim)
defects=("$@")
[ ${#defects[@]} -eq 0 ] && mapfile -t defects < <(python3 tests/mutations/defects.py list | cut -f1)

if [ ! -d "$scratch/.git" ] && [ ! -f "$scratch/.git" ]; then
  git worktree add --detach "$scratch" HEAD >/dev/null || exit 1
fi
git -C "$scratch" checkout --detach -q "$(git rev-parse HEAD)" || exit 1
export CCACHE_BASEDIR=$scratch
# The shared recordings, as the source tree sees them (a scratch tree has no ../shared).
shared=$(cmake -LA -N "$src/build/release" 2>/dev/null | sed -n 's/^MOCAP_SHARED_DATA:PATH=//p')
shared=${shared:-$src/../shared/data}
export MOCAP_STALL_SECONDS=3 MOCAP_FLOOD_SECONDS=2

build_and_test() {  # build_and_test LOG: builds the targets, runs the suite; failures to LOG
  local log=$1
  if ! nice cmake --build "$scratch/build/release" --target "${targets[@]}" -j "$jobs" >"$log.build" 2>&1; then
    echo "BUILD FAILED" >"$log"
    return
  fi
  # The labels of the programs built above (video and install need the whole build).
  (cd "$scratch/build/release" && nice ctest -L '^(unit|net|threads|golden)$' -j "$jobs" \
     --timeout 600 >"$log.ctest" 2>&1)
  sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (\(Failed\|Subprocess aborted\|Timeout\|SEGFAULT\|Exception\|Child aborted\|Not Run\))$/\1/p' \
    "$log.ctest" >"$log"
}

git -C "$scratch" checkout -q -- .
cmake -S "$scratch" -B "$scratch/build/release" -DCMAKE_BUILD_TYPE=Release \
  "-DMOCAP_SHARED_DATA=$shared" >"$scratch/configure.log" 2>&1 || { cat "$scratch/configure.log"; exit 1; }
out=$scratch/results
mkdir -p "$out"
echo "baseline (no defect): building and running the suite"
build_and_test "$out/baseline"
if [ -s "$out/baseline" ]; then
  echo "the unmodified tree fails already; fix that first:"; cat "$out/baseline"; exit 1
fi

holes=0
for d in "${defects[@]}"; do
  git -C "$scratch" checkout -q -- .
  echo "defect $d: applying, building, running the suite"
  if ! python3 tests/mutations/defects.py apply "$d" "$scratch"; then
    echo "did not apply" >"$out/$d"; holes=$((holes + 1)); continue
  fi
  build_and_test "$out/$d"
  [ -s "$out/$d" ] || holes=$((holes + 1))
done
git -C "$scratch" checkout -q -- .

echo
echo "| defect | what it breaks | tests that failed |"
echo "|---|---|---|"
for d in "${defects[@]}"; do
  what=$(python3 tests/mutations/defects.py list | awk -F'\t' -v d="$d" '$1 == d { print $2 }')
  n=$(grep -c . "$out/$d" 2>/dev/null)
  n=${n:-0}
  if [ "$n" -eq 0 ]; then failed="NONE - the suite does not notice"
  else failed="$n: $(paste -sd ';' "$out/$d" | sed 's/;/; /g')"; fi
  echo "| $d | $what | $failed |"
done
[ "$holes" -eq 0 ]
