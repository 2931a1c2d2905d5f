#!/usr/bin/env bash
# Coverage of the fuzz corpora (docs/fuzzing.md). Replays each fuzz/corpus/TARGET (or DIR, e.g.
# build-fuzz/run-TARGET/corpus after a long run) once through two builds of the target:
#   build-fuzz/ (scripts/fuzz-build.sh) with -print_coverage=1: libFuzzer's covered edges, the
#     number a fuzz run reports as cov:, in total and per function;
#   build-cov/, llvm's source-based coverage (-fprofile-instr-generate -fcoverage-mapping, no
#     sanitizers): per file the lines covered, per function whether it ran and which of its
#     lines hold code that never ran.
# and prints them as Markdown tables. Usage:
#   scripts/fuzz-coverage.sh [TARGET[=DIR]...]     (default: forest_fuzz scene_fuzz)
# COV_FILES (a regex of source paths, default per target below) picks the files reported; the
# full report is left in build-cov/TARGET.txt (llvm-cov show, uncovered lines marked).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
specs=("$@")
[ ${#specs[@]} -gt 0 ] || specs=(forest_fuzz scene_fuzz)
llvm_cov=$(command -v llvm-cov-14 || command -v llvm-cov)
llvm_profdata=$(command -v llvm-profdata-14 || command -v llvm-profdata)
targets=()
for s in "${specs[@]}"; do targets+=("${s%%=*}"); done
FUZZ_CMAKE_ARGS=-DCATOPTRIC_FUZZ_DRAW=ON bash scripts/fuzz-build.sh "${targets[@]}" >/dev/null
FUZZ_BUILD_DIR=build-cov FUZZ_CMAKE_ARGS="-DCATOPTRIC_FUZZ_SANITIZERS= -DCATOPTRIC_FUZZ_COVERAGE=ON" \
  bash scripts/fuzz-build.sh "${targets[@]}" >/dev/null
for s in "${specs[@]}"; do
  t=${s%%=*}
  corpus=fuzz/corpus/$t
  [ "$s" = "$t" ] || corpus=${s#*=}
  case $t in
    forest_fuzz) files=${COV_FILES:-src/forest/} ;;
    scene_fuzz) files=${COV_FILES:-src/scene/} ;;
    *) files=${COV_FILES:-src/} ;;
  esac
  rm -f "build-cov/$t".prof*
  # -runs=0: every input of the corpus once, nothing mutated.
  LLVM_PROFILE_FILE="$root/build-cov/$t.profraw" "build-cov/$t" -runs=0 -rss_limit_mb=4096 "$corpus" \
    >"build-cov/$t.replay.log" 2>&1 || { tail -20 "build-cov/$t.replay.log"; exit 1; }
  "$llvm_profdata" merge -sparse "build-cov/$t.profraw" -o "build-cov/$t.profdata"
  "$llvm_cov" export "build-cov/$t" -instr-profile="build-cov/$t.profdata" >"build-cov/$t.json"
  "$llvm_cov" show "build-cov/$t" -instr-profile="build-cov/$t.profdata" -show-line-counts-or-regions \
    $(find src -name '*.cpp' | grep -E "$files" | sort) >"build-cov/$t.txt"
  "build-fuzz/$t" -runs=0 -print_coverage=1 -rss_limit_mb=4096 "$corpus" >"build-cov/$t.edges.log" 2>&1 ||
    { tail -20 "build-cov/$t.edges.log"; exit 1; }
  echo "== $t: $(ls "$corpus" | wc -l) inputs from $corpus;" \
    "libFuzzer: $(grep -o 'cov: [0-9]*' "build-cov/$t.edges.log" | tail -1) of" \
    "$(sed -nE 's/.*\(([0-9]+) inline 8-bit counters\).*/\1/p' "build-cov/$t.edges.log" | head -1) edges"
  python3 scripts/fuzz-coverage-report.py "build-cov/$t.json" "$root/" "$files" "build-cov/$t.edges.log"
done
