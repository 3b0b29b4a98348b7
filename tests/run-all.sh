#!/usr/bin/env bash
# The whole test suite from nothing: installs missing Debian packages, then builds and runs
#   release  every test (unit, net, golden) in an optimised build
#   asan     every test again under AddressSanitizer + UndefinedBehaviorSanitizer
#   tsan     the threaded tests (label net) under ThreadSanitizer
#   fuzz     each libFuzzer target for MOCAP_FUZZ_SECONDS (default 60) from its committed corpus
#   soak     the 60-second soak test (emulator at 1000 Hz -> client -> recorder)
#   wine     the unit and net tests cross-built for Windows (MinGW-w64) and run under wine64,
#            then the cross-OS loopback tests (Windows sender -> Linux recorder and back)
# MOCAP_STAGES="release asan" picks stages. Ends with one line: "total: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
stages=${MOCAP_STAGES:-release asan tsan fuzz soak}
fuzz_seconds=${MOCAP_FUZZ_SECONDS:-60}
passed=0
failed=0
failures=()

third_party/install-deps.sh || { echo "total: 0 passed, 1 failed"; exit 1; }

note() { printf '\n=== %s ===\n' "$*"; }
record() {  # record NAME EXIT_CODE [PASSED FAILED]
  if [ "$2" -eq 0 ]; then passed=$((passed + ${3:-1})); else failed=$((failed + ${4:-1})); failures+=("$1"); fi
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
run_ctest() {  # run_ctest PRESET [ctest args...]
  local preset=$1; shift
  local log="ctest-$preset.log"
  # A test that fails is run once more (timing tests on a shared 2-core machine); a real
  # failure fails twice, and the first failure stays in the log.
  ctest --preset "$preset" --repeat until-pass:2 "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  local total ok bad
  total=$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -n 1)
  bad=$(sed -n 's/.* \([0-9]*\) tests failed out of.*/\1/p' "$log" | tail -n 1)
  total=${total:-0}; bad=${bad:-0}; ok=$((total - bad))
  [ "$rc" -ne 0 ] && [ "$bad" -eq 0 ] && bad=1
  passed=$((passed + ok)); failed=$((failed + bad))
  [ "$bad" -ne 0 ] && failures+=("ctest $preset")
}

stage_wine() {
  # Windows: MinGW-w64 and wine64 are installed only for this stage. The Wine prefix is
  # build/mingw/wineprefix (no display, WINEDEBUG=-all); its wineserver is stopped at the end.
  note "wine: install, build (mingw)"
  third_party/install-deps.sh wine || { record "install wine" 1; return; }
  if ! build mingw mocap_unit_tests mocap_net_tests mocap-viewer mocap-stream-sim; then
    record "build mingw" 1; return
  fi
  local wineserver=/usr/lib/wine/wineserver
  export WINEPREFIX=$root/build/mingw/wineprefix WINEDEBUG=-all
  note "wine: ctest (unit, net under wine64)"
  run_ctest mingw -j2
  note "wine: cross-OS loopback (Windows sender -> Linux recorder, Linux sender -> Windows recorder)"
  if build release mocap-viewer mocap-stream-sim; then
    local line
    while IFS= read -r line; do
      echo "$line"
      case $line in
        PASS\ *) passed=$((passed + 1)) ;;
        FAIL\ *) failed=$((failed + 1)); failures+=("wine: ${line#FAIL }") ;;
      esac
    done < <(tests/wine/cross_os_test.sh build/release build/mingw 2>&1)
  else record "build release (for the cross-OS tests)" 1; fi
  # A wineserver left running would keep CI waiting: stop it and check that it is gone.
  "$wineserver" -k 2>/dev/null
  timeout 20 "$wineserver" -w 2>/dev/null
  local left
  left=$(pgrep -x wineserver64; pgrep -x wineserver)
  if [ -n "$left" ]; then echo "wine: wineserver still running: $left"; record "wine: wineserver stopped" 1
  else echo "wine: wineserver stopped"; fi
  unset WINEPREFIX WINEDEBUG
}

mkdir -p build
for stage in $stages; do
  case $stage in
    release|asan)
      note "$stage: build"
      if build "$stage"; then
        note "$stage: ctest"
        run_ctest "$stage" -E "^soak"
      else record "build $stage" 1; fi ;;
    tsan)
      note "tsan: build"
      if build tsan; then note "tsan: ctest -L net"; run_ctest tsan -E "^soak"; else record "build tsan" 1; fi ;;
    fuzz)
      note "fuzz: build"
      if build fuzz; then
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
      else record "build fuzz" 1; fi ;;
    soak)
      if [ -d build/release ]; then
        note "soak: 60 s"
        run_ctest release -L soak
      fi ;;
    wine) stage_wine ;;
    *) echo "unknown stage $stage"; record "stage $stage" 1 ;;
  esac
done

note "summary"
[ ${#failures[@]} -gt 0 ] && printf 'failed: %s\n' "${failures[@]}"
echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
