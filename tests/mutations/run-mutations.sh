#!/usr/bin/env bash
# Mutation proof: applies each deliberate defect of defects.py to a scratch copy of the
# committed tree (a detached git worktree under $MOCAP_MUTATION_DIR, default
# /tmp/mocap-mutations/<this tree's folder name>), rebuilds in that worktree's existing build tree
# only the programs of the labels that can catch the defect, runs only those labels (the
# stall and flood tests shortened) and writes tests/mutations/RESULTS.md: the commit, the
# dates, and for each defect whether it applied, whether it compiled, the tests that failed.
# A defect is caught only when it applied, compiled and made at least one test fail; the
# script exits 1 if any defect is not caught (or the unmodified tree fails already).
# Not for CI: each defect costs a rebuild of what it touches and a run of its labels.
#   tests/mutations/run-mutations.sh [DEFECT...]     (default: every defect)
set -uo pipefail
cd "$(dirname "$0")/../.."
src=$(pwd)
scratch=${MOCAP_MUTATION_DIR:-/tmp/mocap-mutations/$(basename "$src")}
jobs=${MOCAP_MUTATION_JOBS:-2}
results_md=${MOCAP_MUTATION_RESULTS:-$src/tests/mutations/RESULTS.md}
defects=("$@")
[ ${#defects[@]} -eq 0 ] && mapfile -t defects < <(python3 tests/mutations/defects.py list | cut -f1)
field() { python3 tests/mutations/defects.py list | awk -F'\t' -v d="$1" -v f="$2" '$1 == d { print $f }'; }
for d in "${defects[@]}"; do
  [ -n "$(field "$d" 1)" ] || { echo "no defect named $d (defects.py list)"; exit 2; }
done
# The programs a label's tests run (the unit label holds the cli tests of mocap-viewer).
targets_of() {  # targets_of LABEL...
  local label
  for label in "$@"; do
    case $label in
      unit) echo mocap_unit_tests mocap_viewer_unit_tests mocap-viewer ;;
      net) echo mocap_net_tests mocap-viewer mocap-stream-sim ;;
      threads) echo mocap_thread_tests mocap-viewer mocap-stream-sim ;;
      golden) echo mocap_golden_tests mocap-viewer mocap-stream-sim ;;
      *) echo "unknown label $label" >&2; return 1 ;;
    esac
  done | tr ' ' '\n' | sort -u
}

commit=$(git rev-parse HEAD)
[ -z "$(git status --porcelain --untracked-files=no)" ] ||
  echo "note: uncommitted changes are not tested: the scratch tree is commit ${commit:0:7}"
mkdir -p "$(dirname "$scratch")"
if [ ! -e "$scratch/.git" ]; then
  git worktree add --detach "$scratch" HEAD >/dev/null || exit 1
fi
git -C "$scratch" checkout -q -- . && git -C "$scratch" checkout --detach -q "$commit" || exit 1
export CCACHE_BASEDIR=$scratch
# The shared recordings, as the source tree sees them (a scratch tree has no ../shared).
shared=$(cmake -LA -N "$src/build/release" 2>/dev/null | sed -n 's/^MOCAP_SHARED_DATA:PATH=//p')
shared=${shared:-$src/../shared/data}
export MOCAP_STALL_SECONDS=3 MOCAP_FLOOD_SECONDS=2
started=$(date -u '+%Y-%m-%d %H:%M UTC')

# build_and_test OUT LABEL...: builds the labels' programs, runs the labels. Writes OUT.status
# (compiled / did not compile) and OUT (the names of the tests that failed).
build_and_test() {
  local out=$1; shift
  local targets
  mapfile -t targets < <(targets_of "$@") || return 1
  : >"$out"
  if ! nice cmake --build "$scratch/build/release" --target "${targets[@]}" -j "$jobs" \
       >"$out.build" 2>&1; then
    echo "did not compile" >"$out.status"
    return
  fi
  echo "compiled" >"$out.status"
  local regex
  regex="^($(printf '%s|' "$@" | sed 's/|$//'))\$"
  (cd "$scratch/build/release" && nice ctest -L "$regex" -j "$jobs" --timeout 600 >"$out.ctest" 2>&1)
  sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (\(Failed\|Subprocess aborted\|Timeout\|SEGFAULT\|Exception\|Child aborted\|Not Run\))$/\1/p' \
    "$out.ctest" >"$out"
  # ctest itself failed, naming no test (no tests found, a crash): that is no catch either.
  if ! grep -q 'tests passed\|tests failed' "$out.ctest"; then echo "ctest ran nothing" >"$out.status"; fi
}

cmake -S "$scratch" -B "$scratch/build/release" -DCMAKE_BUILD_TYPE=Release \
  "-DMOCAP_SHARED_DATA=$shared" >"$scratch/configure.log" 2>&1 || { cat "$scratch/configure.log"; exit 1; }
out=$scratch/results
rm -rf "$out"
mkdir -p "$out"
mapfile -t all_labels < <(for d in "${defects[@]}"; do field "$d" 3; done | tr ' ' '\n' | sort -u)
echo "baseline (no defect): building and running ${all_labels[*]}"
build_and_test "$out/baseline" "${all_labels[@]}"
if [ "$(cat "$out/baseline.status")" != compiled ] || [ -s "$out/baseline" ]; then
  echo "the unmodified tree fails already ($(cat "$out/baseline.status")); fix that first:"
  cat "$out/baseline"
  exit 1
fi
baseline_tests=$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$out/baseline.ctest" | tail -n 1)

holes=0
for d in "${defects[@]}"; do
  git -C "$scratch" checkout -q -- .
  read -ra labels <<<"$(field "$d" 3)"
  echo "defect $d: applying, building and running ${labels[*]}"
  if ! python3 tests/mutations/defects.py apply "$d" "$scratch" >"$out/$d.apply" 2>&1; then
    echo "did not apply" >"$out/$d.status"; : >"$out/$d"
  else
    build_and_test "$out/$d" "${labels[@]}"
  fi
  if [ "$(cat "$out/$d.status")" != compiled ] || [ ! -s "$out/$d" ]; then holes=$((holes + 1)); fi
  echo "  $(cat "$out/$d.status"), $(grep -c . "$out/$d") tests failed"
done
git -C "$scratch" checkout -q -- .
# Rebuild the unmodified programs, so the build tree is left as the commit builds it.
nice cmake --build "$scratch/build/release" --target $(targets_of "${all_labels[@]}") -j "$jobs" >/dev/null 2>&1

{
  echo "# Mutation proof: which tests fail for each deliberate defect"
  echo
  echo "Written by \`tests/mutations/run-mutations.sh\` (do not edit by hand): each defect of"
  echo "\`defects.py\` applied to a scratch worktree of the commit, only the programs of the labels"
  echo "that can catch it rebuilt, only those labels run (stall and flood tests shortened, soak"
  echo "left out). A defect is caught only if it applied, compiled and made a test fail."
  echo
  echo "- commit: \`$commit\` ($(git log -1 --format=%cd --date=short "$commit"): $(git log -1 --format=%s "$commit" | cut -c1-80))"
  echo "- run: $started to $(date -u '+%Y-%m-%d %H:%M UTC'), on $(nproc) cores, ../shared/data $([ -d "$shared" ] && echo present || echo absent)"
  echo "- baseline (no defect): labels ${all_labels[*]}, ${baseline_tests:-?} tests, 0 failed"
  echo "- defects run: ${#defects[@]}, not caught: $holes"
  echo
  echo "| defect | what it breaks | labels run | applied | compiled | tests that failed |"
  echo "|---|---|---|---|---|---|"
  for d in "${defects[@]}"; do
    status=$(cat "$out/$d.status")
    applied=yes; compiled=yes
    [ "$status" = "did not apply" ] && { applied=no; compiled="-"; }
    [ "$status" = "did not compile" ] && compiled=no
    n=$(grep -c . "$out/$d")
    if [ "$status" = "ctest ran nothing" ]; then failed="NOT CAUGHT: ctest ran nothing"
    elif [ "$applied" = no ] || [ "$compiled" = no ]; then failed="NOT CAUGHT: $status"
    elif [ "$n" -eq 0 ]; then failed="NOT CAUGHT: 0 - the suite does not notice"
    else failed="$n: $(paste -sd ';' "$out/$d" | sed 's/;/; /g')"; fi
    # A '|' in a test's name or a description would split the table's cell.
    echo "| $d | $(field "$d" 2 | sed 's/|/\\|/g') | $(field "$d" 3) | $applied | $compiled | ${failed//|/\\|} |"
  done
} >"$results_md"
echo "wrote $results_md ($holes of ${#defects[@]} not caught)"
[ "$holes" -eq 0 ]
