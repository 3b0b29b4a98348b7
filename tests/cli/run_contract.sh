#!/bin/sh
# mocap-viewer's command-line contract: runs every line of cases.txt and prints its exit
# status and first stderr line, to be compared with expected.txt. The status is printed by
# its name in the program's own table (--print-exit-codes), so no test types the numbers;
# a code outside the table prints as a number and fails the comparison. A line starting
# with "mocap-stream-sim" runs the sender emulator beside the viewer instead. Usage:
#   run_contract.sh VIEWER GOOD.bvh OUTDIR > actual.txt
viewer=$1 GOOD=$2 OUT=$3
mkdir -p "$OUT"
here=$(dirname "$0")
sim="$(dirname "$viewer")/mocap-stream-sim"
"$viewer" --print-exit-codes > "$OUT/exit-codes" || exit 1
[ -s "$OUT/exit-codes" ] || { echo "no exit codes from $viewer --print-exit-codes"; exit 1; }
"$sim" --print-exit-codes | cmp -s - "$OUT/exit-codes" || echo "mocap-stream-sim's exit codes differ"
grep -v '^#' "$here/cases.txt" | grep -v '^$' | while IFS= read -r line; do
  program=$viewer
  args=$line
  case $line in
    mocap-stream-sim*) program=$sim args=${line#mocap-stream-sim} ;;
  esac
  args=$(printf '%s' "$args" | sed "s|\$GOOD|$GOOD|g; s|\$OUT|$OUT|g")
  # shellcheck disable=SC2086
  eval "\"$program\" $args" > "$OUT/stdout" 2> "$OUT/stderr" < /dev/null
  code=$?
  name=$(awk -v c="$code" '$1 == c { print $2 }' "$OUT/exit-codes")
  err=$(head -n 1 "$OUT/stderr" | sed "s|$GOOD|GOOD|g; s|$OUT|OUT|g; s|$viewer|mocap-viewer|g")
  printf '%s\n  exit %s: %s\n' "$line" "${name:-$code}" "$err"
done
