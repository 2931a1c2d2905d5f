#!/usr/bin/env bash
# A long fuzz run of one libFuzzer target, outside CI (docs/fuzzing.md):
#   scripts/fuzz.sh TARGET SECONDS        e.g. scripts/fuzz.sh forest_fuzz 600
# Builds TARGET in build-fuzz/ (scripts/fuzz-build.sh: clang, -fsanitize=fuzzer,address,undefined)
# and fuzzes it for SECONDS with leak detection, starting from a copy of fuzz/corpus/TARGET in
# build-fuzz/run-TARGET/ (fuzz/TARGET.dict is used if there is one). Then prints the covered
# edges (libFuzzer's cov:), features, corpus size, executions and exec/s. Exits 1 on a crash,
# a sanitizer report, a leak, a timeout or running out of memory; the reproducer is in
# build-fuzz/run-TARGET/ (replay: build-fuzz/TARGET FILE).
# FUZZ_JOBS=2 runs two jobs at once (never more: the machine has 2 cores); FUZZ_MERGE=1 adds the
# inputs that found new coverage to fuzz/corpus/TARGET; FUZZ_ARGS adds libFuzzer flags.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
[ $# -eq 2 ] || { echo "usage: scripts/fuzz.sh TARGET SECONDS" >&2; exit 2; }
target=$1 secs=$2 jobs=${FUZZ_JOBS:-1}
case $jobs in 1 | 2) ;; *) echo "fuzz.sh: FUZZ_JOBS must be 1 or 2" >&2; exit 2 ;; esac
[ -d "fuzz/corpus/$target" ] || { echo "fuzz.sh: no corpus fuzz/corpus/$target" >&2; exit 2; }
FUZZ_CMAKE_ARGS="-DCATOPTRIC_FUZZ_DRAW=ON ${FUZZ_CMAKE_ARGS:-}" bash scripts/fuzz-build.sh "$target" >/dev/null
bin=$root/build-fuzz/$target
work=$root/build-fuzz/run-$target
rm -rf "$work"
mkdir -p "$work/corpus"
cp "fuzz/corpus/$target/"* "$work/corpus/"
# Slow inputs (the largest forests decode for a tenth of a second under ASan) get less of the
# fuzzer's time than fast ones.
args=(-max_total_time="$secs" -rss_limit_mb=2048 -max_len="${FUZZ_MAX_LEN:-65536}" -timeout=30
      -entropic_scale_per_exec_time=1 -print_final_stats=1 -artifact_prefix="$work/")
[ -f "fuzz/$target.dict" ] && args+=(-dict="$root/fuzz/$target.dict")
[ "$jobs" -gt 1 ] && args+=(-jobs="$jobs" -workers="$jobs")
export ASAN_OPTIONS=detect_leaks=1:${ASAN_OPTIONS:-}
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}
echo "fuzz.sh: $target for $secs s on $jobs core(s), log in $work/"
rc=0
# shellcheck disable=SC2086  # FUZZ_ARGS is a list of flags
(cd "$work" && "$bin" "${args[@]}" ${FUZZ_ARGS:-} "$work/corpus" >"$work/log" 2>&1) || rc=$?
for log in "$work/log" "$work"/fuzz-*.log; do
  [ -f "$log" ] || continue
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  [ -n "$last" ] || continue
  echo "fuzz.sh: $(basename "$log"): $(sed -E 's/^#([0-9]+)\s+\S+\s+(cov: [0-9]+ ft: [0-9]+ corp: \S+).*(exec\/s: [0-9]+).*/\1 executions, \2, \3/' <<<"$last")"
  grep -E 'stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" | sed 's/^/  /' || true
done
artifacts=$(find "$work" -maxdepth 1 -regex '.*/\(crash\|leak\|timeout\|oom\|slow-unit\)-.*' | sort)
if [ "$rc" -ne 0 ] || [ -n "$artifacts" ]; then
  grep -hE -A30 '==ERROR|runtime error|SUMMARY|Live Heap Allocations|ERROR: libFuzzer' "$work"/log "$work"/fuzz-*.log 2>/dev/null | head -60
  echo "fuzz.sh: $target FAILED (exit $rc); reproducers: ${artifacts:-none}"
  exit 1
fi
if [ "${FUZZ_MERGE:-0}" = 1 ]; then
  "$bin" -merge=1 -rss_limit_mb=2048 "fuzz/corpus/$target" "$work/corpus" >"$work/merge.log" 2>&1
  echo "fuzz.sh: merged into fuzz/corpus/$target: $(grep -o '[0-9]* new files with [0-9]* new features' "$work/merge.log" | tail -1)"
fi
echo "fuzz.sh: $target ok"
