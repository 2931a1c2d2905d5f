#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install the packages, build a Release build, and
# run the main job on a bundled sample: the curvilinear trapezoid method builds the forest of
# visible patches, which is drawn as a vector PDF and checked against the reference ray tracer.
# Usage: scripts/setup.sh [SAMPLE.json] (default: samples/five-balls.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
bash scripts/build.sh
sample="${1:-samples/five-balls.json}"
name="$(basename "$sample" .json)"
mkdir -p out
./build/catoptric build "$sample" -o "out/$name.cpf"
./build/catoptric draw "out/$name.cpf" -o "out/$name.pdf"
./build/catoptric render "$sample" -o "out/$name-rt.png" --spp 4 -q
./build/catoptric accuracy "$sample" -q
echo "setup: out/$name.pdf (CTM forest out/$name.cpf drawn by the Cairo PDF driver), out/$name-rt.png (ray tracer)"
