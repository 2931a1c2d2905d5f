#!/usr/bin/env bash
# A short fuzz run: builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz, then
# runs each for FUZZ_SECONDS (default 12; the whole test, build included, about 100 s)
# from the starting corpora (fuzz/corpus/forest_fuzz and scene_fuzz; long runs: scripts/fuzz.sh,
# docs/fuzzing.md). Registered as the ctest test fuzz_smoke. Exit 77 (skipped) without clang,
# except under CI=true, where a missing clang is a failure (exit 1): CI must never pass with the
# fuzzers skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
secs=${FUZZ_SECONDS:-12}
if ! command -v clang++ >/dev/null; then
  if [ "${CI:-}" = true ]; then echo "fuzz_smoke: CI=true but clang++ is not installed: FAILED"; exit 1; fi
  echo "fuzz_smoke: clang++ not found, skipped"; exit 77
fi
FUZZ_CMAKE_ARGS=-DCATOPTRIC_FUZZ_DRAW=OFF bash scripts/fuzz-build.sh forest_fuzz scene_fuzz >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/forest" "$work/scene"
cp fuzz/corpus/forest_fuzz/* "$work/forest/"
cp fuzz/corpus/scene_fuzz/* "$work/scene/"
for t in forest scene; do
  echo "fuzz_smoke: ${t}_fuzz for ${secs} s"
  (cd "$work" && "$root/build-fuzz/${t}_fuzz" -max_total_time="$secs" -rss_limit_mb=1024 \
      -max_len=65536 -print_final_stats=1 "$work/$t" 2>"$work/$t.log") || {
    tail -50 "$work/$t.log"; echo "fuzz_smoke: ${t}_fuzz FAILED"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/$t.log" || true
done
echo "fuzz_smoke: ok"
