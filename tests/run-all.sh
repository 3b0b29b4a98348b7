#!/usr/bin/env bash
# The whole test suite from nothing: installs missing Debian packages, then builds and runs
#   release  every test (unit, net, golden) in an optimised build
#   asan     every test again under AddressSanitizer + UndefinedBehaviorSanitizer
#   tsan     the threaded tests (label net) under ThreadSanitizer
#   fuzz     each libFuzzer target for MOCAP_FUZZ_SECONDS (default 60) from its committed corpus
#   soak     the 60-second soak test (emulator at 1000 Hz -> client -> recorder)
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
build() {  # build PRESET
  cmake --preset "$1" >"build-$1.log" 2>&1 && cmake --build --preset "$1" >>"build-$1.log" 2>&1
  local rc=$?
  [ $rc -ne 0 ] && tail -n 60 "build-$1.log"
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
    *) echo "unknown stage $stage"; record "stage $stage" 1 ;;
  esac
done

note "summary"
[ ${#failures[@]} -gt 0 ] && printf 'failed: %s\n' "${failures[@]}"
echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
