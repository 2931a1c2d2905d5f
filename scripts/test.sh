#!/usr/bin/env bash
# The whole test suite: builds what is missing, then runs every test through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
if [ "${CI:-}" != true ]; then
  exec ctest --output-on-failure --parallel "$(nproc)" "$@"
fi
# CI: a skipped test is a failure too (the POV-Ray cross-check and fuzz_smoke fail by
# themselves under CI=true when their tools are missing; this catches any other skip).
log=$(mktemp)
trap 'rm -f "$log"' EXIT
ctest --output-on-failure --parallel "$(nproc)" "$@" | tee "$log"
if grep -q "(Skipped)" "$log"; then
  echo "test.sh: CI=true, but tests were skipped (listed above)" >&2
  exit 1
fi
