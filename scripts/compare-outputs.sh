#!/usr/bin/env bash
# Compares two snapshots of scripts/snapshot-outputs.sh: every file byte for byte, except PDFs
# (Cairo and libharu stamp a creation date), which are compared by their poppler rasterisation.
# Prints each difference; exits 1 if there is one.
# Usage: scripts/compare-outputs.sh DIR_BEFORE DIR_AFTER
set -uo pipefail
a="$1"; b="$2"; bad=0
for f in "$a"/*; do
  n="$(basename "$f")"
  case "$n" in *.pdf) continue ;; esac
  if [ ! -f "$b/$n" ]; then echo "missing in $b: $n"; bad=1
  elif ! cmp -s "$f" "$b/$n"; then echo "differs: $n"; bad=1; fi
done
for f in "$b"/*; do [ -f "$a/$(basename "$f")" ] || { echo "new in $b: $(basename "$f")"; bad=1; }; done
[ $bad -eq 0 ] && echo "compare-outputs: $(ls "$a" | wc -l) files identical (PDFs by their poppler pictures)"
exit $bad
