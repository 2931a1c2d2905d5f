#!/usr/bin/env bash
# Writes every sample through every method and driver into OUTDIR, so that two builds can be
# compared file by file (scripts/compare-outputs.sh). Used to check that a refactoring leaves
# output unchanged: forest bytes, raster pixels, PDF and SVG pictures.
# Usage: scripts/snapshot-outputs.sh CATOPTRIC_BINARY OUTDIR [SAMPLE.json ...]
# The molecule is built at depth 1 (its full build is slow); pass samples to choose others.
set -euo pipefail
bin="$(realpath "$1")"; out="$2"; shift 2
cd "$(dirname "$0")/.."
mkdir -p "$out"
samples=("$@")
[ ${#samples[@]} -gt 0 ] || samples=(samples/*.json)
for s in "${samples[@]}"; do
  n="$(basename "$s" .json)"
  depth=(); [ "$n" = molecule ] && depth=(--depth 1)
  "$bin" build "$s" -o "$out/$n.cpf" "${depth[@]}" --threads 2 -q
  for ext in png pgm pwg svg hpgl; do "$bin" draw "$out/$n.cpf" -o "$out/$n.$ext" --size 256x256 2>/dev/null || \
    "$bin" draw "$out/$n.cpf" -o "$out/$n.$ext"; done
  "$bin" draw "$out/$n.cpf" -o "$out/$n.pdf"
  "$bin" draw "$out/$n.cpf" -o "$out/$n-haru.pdf" --driver pdf-haru
  for m in rt mpa mzm spa; do
    "$bin" render "$s" --method "$m" -o "$out/$n-$m.png" --size 128x128 "${depth[@]}" -q 2>/dev/null || \
      "$bin" render "$s" --method "$m" -o "$out/$n-$m.png" "${depth[@]}" -q
  done
  for p in "$out/$n.pdf" "$out/$n-haru.pdf"; do pdftoppm -r 36 -png "$p" "${p%.pdf}-poppler"; done
done
