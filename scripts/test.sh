#!/usr/bin/env bash
# The whole test suite: builds what is missing, then runs every test through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure --parallel "$(nproc)" "$@"
