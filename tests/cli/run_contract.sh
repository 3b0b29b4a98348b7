#!/bin/sh
# mocap-viewer's command-line contract: runs every line of cases.txt and prints its exit
# code and first stderr line, to be compared with expected.txt (what the program printed
# before the options table replaced the hand-written command line). Usage:
#   run_contract.sh VIEWER GOOD.bvh OUTDIR > actual.txt
viewer=$1 GOOD=$2 OUT=$3
mkdir -p "$OUT"
here=$(dirname "$0")
grep -v '^#' "$here/cases.txt" | grep -v '^$' | while IFS= read -r line; do
  args=$(printf '%s' "$line" | sed "s|\$GOOD|$GOOD|g; s|\$OUT|$OUT|g")
  # shellcheck disable=SC2086
  eval "\"$viewer\" $args" > "$OUT/stdout" 2> "$OUT/stderr" < /dev/null
  code=$?
  err=$(head -n 1 "$OUT/stderr" | sed "s|$GOOD|GOOD|g; s|$OUT|OUT|g; s|$viewer|mocap-viewer|g")
  printf '%s\n  exit %s: %s\n' "$line" "$code" "$err"
done
