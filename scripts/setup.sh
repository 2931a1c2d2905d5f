#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install the packages, build a Release build,
# and render a bundled sample. Usage: scripts/setup.sh [SAMPLE.json] (default: five-balls).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
bash scripts/build.sh
sample="${1:-samples/five-balls.json}"
mkdir -p out
name="$(basename "$sample" .json)"
./build/catoptric render "$sample" -o "out/$name.png" --spp 4
echo "setup: rendered $sample -> out/$name.png"
