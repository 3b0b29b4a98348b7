# The reason a skipped test gave: the first "SKIPPED: ..." line of its output in CTest's full
# log (Testing/Temporary/LastTest.log). Used by tests/run-all.sh and checked by
# tests/runner/check_verdicts.sh.  awk -v name="TEST NAME" -f skip_reason.awk LastTest.log
index($0, "Testing: " name) && substr($0, index($0, "Testing: ") + 9) == name { inside = 1; next }
inside && /SKIPPED:/ { sub(/.*SKIPPED: */, ""); print; exit }
inside && index($0, "\"" name "\" end time") { exit }
