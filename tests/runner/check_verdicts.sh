#!/bin/sh
# Runs the fixture's test cases through CTest (a small CTest tree generated beside the build,
# with the same properties as every doctest suite) and checks the verdict CTest gives each,
# and that a skip's reason is in CTest's log where tests/run-all.sh reads it.
# usage: check_verdicts.sh CTEST DIR
ctest=$1 dir=$2
rm -rf "$dir/Testing"
out=$("$ctest" --test-dir "$dir" 2>&1)
echo "$out"
status=0
expect() {  # expect NAME VERDICT: CTest's line for NAME ends in VERDICT
  line=$(printf '%s\n' "$out" | grep -F "Test #" | grep -F "$1 " )
  case $line in
    *"$2"*) echo "ok: '$1' is $2" ;;
    *) echo "FAIL: '$1' should be $2: ${line:-no line}"; status=1 ;;
  esac
}
expect "fixture: a failing subcase beside a skipped one" "***Failed"
expect "fixture: only a skip" "***Skipped"
expect "fixture: a skip beside a passing check" "Passed"
expect "fixture: a failing check after a skip message" "***Failed"
expect "fixture: an exception beside a skip" "***Failed"
log="$dir/Testing/Temporary/LastTest.log"
# The reason as tests/run-all.sh lists it, read the way it reads it.
reason=$(awk -v name="fixture: only a skip" -f "$(dirname "$0")/../tools/skip_reason.awk" "$log")
if [ "$reason" = "the fixture's only part cannot run" ]; then
  echo "ok: run-all.sh's skip listing reads the reason: $reason"
else
  echo "FAIL: run-all.sh's skip listing reads '$reason' from $log"; status=1
fi
# The passing case still names its skipped part.
if grep -q "SKIPPED: the fixture's optional part" "$log"; then
  echo "ok: the passing case names its skipped part"
else
  echo "FAIL: the passing case's skipped part is not named in $log"; status=1
fi
[ "$status" -eq 0 ] && echo "PASS: every verdict as expected"
exit "$status"
