#!/usr/bin/env bash
# Same-run benchmark comparison of this tree against an older commit: every benchmark of
# tests/bench that both builds have runs REPS times on each, interleaved (old, new, then
# new, old, ...: a machine that gets busier mid-run weighs on both alike), and the key
# figures are reported as new/old with the spread of the per-repetition ratios. A figure
# is "within noise" when its median ratio is no further from 1 than the old build's own
# repetition-to-repetition spread (max/min - 1) or when the per-repetition ratios straddle 1.
#   tests/tools/bench_compare.sh [--old REV] [--old-build DIR] [--reps N] [--out FILE.md]
# REV defaults to 3c5aef4 (the commit before the house work of issue 10); it is checked out
# into build/bench-old/src and built there (release preset, bench targets only) unless
# --old-build names a build directory that has them. This tree's build/release is built
# (bench targets) if they are missing. Linux only (the benchmarks read /proc).
set -uo pipefail
cd "$(dirname "$0")/../.."
old_rev=3c5aef4 old_build="" reps=3 out=build/release/bench-compare.md
while [ $# -gt 0 ]; do
  case $1 in
    --old) old_rev=$2; shift 2 ;;
    --old-build) old_build=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: $0 [--old REV] [--old-build DIR] [--reps N] [--out FILE.md]" >&2; exit 2 ;;
  esac
done
benches="bench_bvh_reader bench_frame_decoder bench_stream_latency bench_stream_cpu bench_render_frame bench_workflow_per_frame"
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(cd .. && pwd)}

build_benches() {  # DIR(source) BUILD
  (cd "$1" && cmake --preset release >/dev/null && nice cmake --build --preset release --target $benches) \
    >"$2.bench-build.log" 2>&1 || { tail -n 30 "$2.bench-build.log"; echo "bench_compare: build failed in $1" >&2; exit 1; }
}
new_build=build/release
[ -x "$new_build/tests/bench_frame_decoder" ] || build_benches . "$new_build"
if [ -z "$old_build" ]; then
  src=build/bench-old/src
  if [ ! -d "$src" ]; then
    mkdir -p build/bench-old
    git worktree add --detach "$src" "$old_rev" >/dev/null || exit 1
  fi
  old_build=$src/build/release
  [ -x "$old_build/tests/bench_frame_decoder" ] || build_benches "$src" "$old_build"
fi

logs=build/release/bench-compare-logs
rm -rf "$logs"; mkdir -p "$logs"
# Shorter than tests/run-benchmarks.sh's runs, so that several repetitions fit: 10 s of the
# 120 Hz latency stream, 5 s of the CPU one, 100 rendered frames.
declare -A args=([bench_stream_cpu]="--seconds 5" [bench_stream_latency]="--frames 1200"
                 [bench_render_frame]="100")
for ((r = 1; r <= reps; r++)); do
  order="old new"; [ $((r % 2)) -eq 0 ] && order="new old"
  for b in $benches; do
    for side in $order; do
      dir=$old_build; [ "$side" = new ] && dir=$new_build
      [ -x "$dir/tests/$b" ] || continue
      if [ "$b" = bench_stream_latency ]; then
        for fmt in text binary; do
          echo "rep $r: $side $b --format $fmt" >&2
          # shellcheck disable=SC2086
          "$dir/tests/$b" ${args[$b]} --format $fmt >"$logs/${b}_$fmt.$side.$r.log" 2>&1
        done
      else
        echo "rep $r: $side $b" >&2
        # shellcheck disable=SC2086
        "$dir/tests/$b" ${args[$b]:-} >"$logs/$b.$side.$r.log" 2>&1
      fi
    done
  done
done
python3 "$(dirname "$0")/bench_compare_table.py" "$logs" "$reps" "$old_rev" | tee "$out"
echo "bench_compare: table in $out, logs in $logs" >&2
