#!/bin/sh
# Every line of help.txt (mocap-viewer's --help: every flag, value name, domain, default and
# text) is still in the help. New options may add lines; a changed wording changes help.txt.
viewer=$1
here=$(dirname "$0")
actual=$("$viewer" --help | sed 's|^Usage: .*mocap-viewer |Usage: mocap-viewer |') || exit 1
missing=0
while IFS= read -r line; do
  if ! printf '%s\n' "$actual" | grep -Fxq -- "$line"; then
    echo "missing from --help: $line"
    missing=1
  fi
done < "$here/help.txt"
[ $missing -eq 0 ] && echo "all $(wc -l < "$here/help.txt") lines present"
exit $missing
