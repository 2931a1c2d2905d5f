#!/usr/bin/env bash
# Builds libFuzzer targets with clang (CATOPTRIC_FUZZ=ON; ASan + UBSan + libFuzzer) in
# build-fuzz/, configuring it once. Usage: scripts/fuzz-build.sh TARGET...
# FUZZ_BUILD_DIR picks another tree and FUZZ_CMAKE_ARGS sets cache entries, also in a tree
# configured before (-DCATOPTRIC_FUZZ_DRAW=OFF for fuzz_smoke; the coverage build of
# scripts/fuzz-coverage.sh). Honours CMAKE_CXX_COMPILER_LAUNCHER (ccache).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${FUZZ_BUILD_DIR:-build-fuzz}
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
# shellcheck disable=SC2206  # FUZZ_CMAKE_ARGS is a list of arguments
extra=(${FUZZ_CMAKE_ARGS:-})
if [ ! -f "$dir/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$dir" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCATOPTRIC_FUZZ=ON -DCATOPTRIC_TESTS=OFF -DCATOPTRIC_BENCH=OFF "${extra[@]}" >/dev/null
elif [ ${#extra[@]} -gt 0 ]; then
  cmake -S . -B "$dir" "${extra[@]}" >/dev/null
fi
cmake --build "$dir" --target "$@" --parallel 2
