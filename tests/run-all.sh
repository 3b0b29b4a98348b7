#!/usr/bin/env bash
# The whole test suite from nothing: installs missing Debian packages, then builds and runs
#   release  every test (unit, net, golden) in an optimised build
#   asan     every test again under AddressSanitizer + UndefinedBehaviorSanitizer
#   tsan     every threaded test (labels net, threads) under ThreadSanitizer
#   fuzz     each libFuzzer target for MOCAP_FUZZ_SECONDS (default 30) from its committed corpus
#   soak     the 60-second soak test (emulator at 1000 Hz -> client -> recorder)
#   wine     the unit and net tests cross-built for Windows (MinGW-w64) and run under wine64,
#            then the cross-OS loopback tests (Windows sender -> Linux recorder and back)
# MOCAP_STAGES="release asan" picks stages. Nothing is retried: a test that fails once is a
# failure. Skipped tests are listed by name with their reason. Ends with two lines:
#   stages: release N s, tsan N s, ...
#   total: N passed, N failed, N skipped
# A stage is a function stage_NAME; adding one is adding a function and its name to `stages`.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
# ccache keys on paths below this directory relatively: a fresh clone anywhere reuses the
# objects another tree of the project compiled on this machine.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
# Default: every stage (release, asan, tsan, fuzz at 30 s a target, soak, wine: the Windows
# cross-build under wine64).
stages=${MOCAP_STAGES:-release asan tsan fuzz soak wine}
fuzz_seconds=${MOCAP_FUZZ_SECONDS:-30}
passed=0
failed=0
skipped=0
failures=()
skips=()
times=()

third_party/install-deps.sh || { echo "total: 0 passed, 1 failed, 0 skipped"; exit 1; }

note() { printf '\n=== %s ===\n' "$*"; }
record() {  # record NAME EXIT_CODE: one result that is not a CTest test
  if [ "$2" -eq 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); failures+=("$1"); fi
}
build() {  # build PRESET [TARGET...]: configure and build (only TARGETs when given)
  local preset=$1; shift
  local targets=()
  [ $# -gt 0 ] && targets=(--target "$@")
  cmake --preset "$preset" >"build-$preset.log" 2>&1 &&
    cmake --build --preset "$preset" "${targets[@]}" >>"build-$preset.log" 2>&1
  local rc=$?
  [ $rc -ne 0 ] && tail -n 60 "build-$preset.log"
  return $rc
}
# The reason a skipped test gave: its "SKIPPED: ..." line in CTest's full log.
skip_reason() {  # skip_reason PRESET TEST_NAME
  awk -v name="$2" -f tests/tools/skip_reason.awk "build/$1/Testing/Temporary/LastTest.log" 2>/dev/null
}
run_ctest() {  # run_ctest PRESET [ctest args...]: every test once, counted by its outcome
  local preset=$1; shift
  local log="ctest-$preset.log"
  ctest --preset "$preset" "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  local total bad skip name
  # CTest's closing lists name each test that failed and each that did not run (skipped).
  total=$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -n 1)
  bad=0; skip=0
  while IFS= read -r name; do
    bad=$((bad + 1)); failures+=("$preset: $name")
  done < <(ctest_list "$log" "The following tests FAILED:")
  while IFS= read -r name; do
    skip=$((skip + 1)); skips+=("$preset: $name: $(skip_reason "$preset" "$name")")
  done < <(ctest_list "$log" "The following tests did not run:")
  # ctest failed but named no test (it crashed, or found no tests).
  if [ "$rc" -ne 0 ] && [ "$bad" -eq 0 ]; then bad=1; failures+=("ctest $preset (exit $rc)"); fi
  passed=$((passed + ${total:-0} - bad - skip)); failed=$((failed + bad))
  skipped=$((skipped + skip))
}
# The test names of one of CTest's closing lists ("\t 12 - name (Failed)").
ctest_list() {  # ctest_list LOG HEADING
  awk -v heading="$2" '
    $0 == heading { inside = 1; next }
    inside && /^[ \t]+[0-9]+ - / { sub(/^[ \t]+[0-9]+ - /, ""); sub(/ \([^()]*\)$/, ""); print; next }
    inside { inside = 0 }' "$1"
}

stage_release() {
  note "release: build"
  if build release; then note "release: ctest"; run_ctest release -E "^soak"
  else record "build release" 1; fi
}
stage_asan() {
  # Every test program and the programs the tests run; not the benchmarks (no tests) nor the
  # install tests (they package the build; the release stage runs them).
  note "asan: build"
  if build asan mocap_unit_tests mocap_net_tests mocap_thread_tests mocap_golden_tests \
       mocap_viewer_unit_tests mocap_video_tests mocap-viewer mocap-stream-sim mocap-make-demo-clip; then
    note "asan: ctest"; run_ctest asan -E "^soak|^mocap_soak_tests_NOT_BUILT" -LE install
  else record "build asan" 1; fi
}
stage_tsan() {
  # Only the programs with threads: the net suite (stream client, server, recorder writer),
  # the threads suite (LiveSource, the background loader, the demo sender, the video encoder
  # thread) and the programs they start.
  note "tsan: build"
  if build tsan mocap_net_tests mocap_thread_tests mocap-viewer mocap-stream-sim; then
    note "tsan: ctest -L 'net|threads'"; run_ctest tsan -E "^soak"
  else record "build tsan" 1; fi
}
stage_fuzz() {
  note "fuzz: build"
  local targets=() src
  for src in tests/fuzz/*.cpp; do src=${src##*/}; targets+=("fuzz_${src%.cpp}"); done
  if ! build fuzz "${targets[@]}"; then record "build fuzz" 1; return; fi
  local fuzzer name work
  for fuzzer in build/fuzz/tests/fuzz_*; do
    [ -x "$fuzzer" ] || continue
    name=${fuzzer##*/fuzz_}
    work=$(mktemp -d)
    cp -r "tests/fuzz/corpus/$name/." "$work/" 2>/dev/null || true
    note "fuzz: $name for ${fuzz_seconds}s"
    (cd "$work" && "$root/$fuzzer" -max_total_time="$fuzz_seconds" -rss_limit_mb=2048 \
       -timeout=10 -print_final_stats=1 "$work" 2>&1 | tail -n 25)
    record "fuzz $name" "${PIPESTATUS[0]}"
    rm -rf "$work"
  done
}
stage_soak() {
  if [ ! -x build/release/tests/mocap_soak_tests ]; then
    note "soak: build"
    build release mocap_soak_tests || { record "build soak" 1; return; }
  fi
  note "soak: 60 s"
  run_ctest release -L soak
}

stage_wine() {
  # Windows: MinGW-w64, wine64 and NSIS are installed only for this stage. GLFW and ImGui for
  # Windows are built from Debian's source packages once per version and toolchain
  # (/var/cache/mocap-viewer, third_party/build-windows-deps.sh). The Wine prefix is
  # build/mingw/wineprefix (WINEDEBUG=-all); the installer gets a fresh prefix of its own.
  # One wineserver serves the stage (started here, its services on /dev/null: see
  # third_party/wine-run.sh) and is stopped at the end, checked gone. Every test has CTest's
  # 300 s timeout (the mingw test preset); every script's program runs under timeout(1).
  local t0 t
  t0=$(date +%s)
  note "wine: install, build (mingw)"
  third_party/install-deps.sh wine || { record "install wine" 1; return; }
  if ! build mingw mocap_unit_tests mocap_net_tests mocap_viewer_unit_tests mocap-viewer \
               mocap-stream-sim; then
    record "build mingw" 1; return
  fi
  local wineserver=/usr/lib/wine/wineserver
  export WINEPREFIX=$root/build/mingw/wineprefix WINEDEBUG=-all LC_ALL=C.UTF-8
  # The prefix is made on first use (wine-run.sh); then a server that stays until -k.
  third_party/wine-run.sh cmd.exe /c exit </dev/null >/dev/null 2>&1
  "$wineserver" -p </dev/null >/dev/null 2>&1
  t=$(date +%s); echo "wine: build $((t - t0)) s"; t0=$t
  note "wine: ctest (unit, net under wine64)"
  run_ctest mingw -j2
  t=$(date +%s); echo "wine: ctest $((t - t0)) s"; t0=$t
  # The scripts print PASS/FAIL/SKIP lines; each counts as one test.
  local script line
  if build release mocap-viewer mocap-stream-sim mocap_golden_compare; then
    for script in "cross_os_test.sh build/release build/mingw" \
                  "golden_scenes_test.sh build/release build/mingw" \
                  "live_window_test.sh build/release build/mingw" \
                  "installer_test.sh build/mingw"; do
      note "wine: tests/wine/$script"
      while IFS= read -r line; do
        echo "$line"
        case $line in
          PASS\ *) passed=$((passed + 1)) ;;
          FAIL\ *) failed=$((failed + 1)); failures+=("wine: ${line#FAIL }") ;;
          SKIP\ *) skipped=$((skipped + 1)); skips+=("wine: ${line#SKIP }") ;;
        esac
      done < <(read -r -a words <<<"$script"; "tests/wine/${words[0]}" "${words[@]:1}" 2>&1)
      t=$(date +%s); echo "wine: ${script%% *} $((t - t0)) s"; t0=$t
    done
  else record "build release (for the cross-OS tests)" 1; fi
  # A wineserver left running would keep CI waiting: stop it and check that it is gone.
  "$wineserver" -k 2>/dev/null
  timeout 20 "$wineserver" -w 2>/dev/null
  # This prefix's server works in a folder named after the prefix's device and inode.
  local left server_dir pid
  server_dir=$(stat -c '%d %i' "$WINEPREFIX" | { read -r d i; printf 'server-%x-%x' "$d" "$i"; })
  left=$(for pid in $(pgrep -x wineserver64; pgrep -x wineserver); do
    case $(readlink "/proc/$pid/cwd" 2>/dev/null) in */"$server_dir") echo "$pid" ;; esac; done)
  if [ -n "$left" ]; then echo "wine: wineserver still running: $left"; record "wine: wineserver stopped" 1
  else echo "wine: wineserver stopped"; fi
  unset WINEPREFIX WINEDEBUG LC_ALL
}

mkdir -p build
for stage in $stages; do
  if ! declare -F "stage_$stage" >/dev/null; then
    echo "unknown stage $stage"; record "stage $stage" 1; continue
  fi
  start=$(date +%s)
  "stage_$stage"
  times+=("$stage $(( $(date +%s) - start )) s")
done

note "summary"
[ ${#skips[@]} -gt 0 ] && printf 'skipped: %s\n' "${skips[@]}"
[ ${#failures[@]} -gt 0 ] && printf 'failed: %s\n' "${failures[@]}"
# Each stage's time, on the line just before the closing one (which stays as it is).
stage_line=""
for t in "${times[@]}"; do stage_line+="${stage_line:+, }$t"; done
echo "stages: $stage_line"
echo "total: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
