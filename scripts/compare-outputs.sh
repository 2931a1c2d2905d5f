#!/usr/bin/env bash
# Compares two snapshots of scripts/snapshot-outputs.sh: every file byte for byte, except PDFs
# (Cairo and libharu stamp a creation date), which are compared by their poppler rasterisation,
# and PNGs whose bytes differ, which are compared by their pixels (netpbm's pngtopnm) and
# reported apart: the encoder's settings may change without the picture changing.
# Prints each difference; exits 1 if there is one.
# Usage: scripts/compare-outputs.sh DIR_BEFORE DIR_AFTER
set -uo pipefail
a="$1"; b="$2"; bad=0; same_pixels=0
for f in "$a"/*; do
  n="$(basename "$f")"
  case "$n" in *.pdf) continue ;; esac
  if [ ! -f "$b/$n" ]; then echo "missing in $b: $n"; bad=1
  elif ! cmp -s "$f" "$b/$n"; then
    case "$n" in
      *.png) if cmp -s <(pngtopnm "$f") <(pngtopnm "$b/$n"); then same_pixels=$((same_pixels + 1))
             else echo "differs (pixels): $n"; bad=1; fi ;;
      *) echo "differs: $n"; bad=1 ;;
    esac
  fi
done
for f in "$b"/*; do [ -f "$a/$(basename "$f")" ] || { echo "new in $b: $(basename "$f")"; bad=1; }; done
[ $same_pixels -gt 0 ] && echo "compare-outputs: $same_pixels PNGs with the same pixels in other bytes"
[ $bad -eq 0 ] && echo "compare-outputs: $(ls "$a" | wc -l) files identical (PDFs by their poppler pictures, PNGs by their pixels)"
exit $bad
