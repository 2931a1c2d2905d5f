#!/usr/bin/env bash
# Installs every Debian 12 package catoptric needs to build, test and benchmark.
# Idempotent: packages already present are left alone.
set -euo pipefail
PKGS=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # core libraries
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libglm-dev
  libcairo2-dev libhpdf-dev libpng-dev zlib1g-dev libqpdf-dev
  nlohmann-json3-dev libcli11-dev libpolyclipping-dev libtbb-dev libjemalloc-dev
  # structure files (src/import): gemmi and the PEGTL its CIF parser needs; the gemmi CLI;
  # PyMOL's data files (real PDB entries the import tests read)
  gemmi-dev tao-pegtl-dev gemmi pymol-data
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  # fuzzing: llvm-symbolizer for sanitizer stack traces, llvm-cov and llvm-profdata for coverage
  llvm-14
  # third-party readers the driver tests check our files with
  qpdf poppler-utils librsvg2-bin libxml2-utils hp2xx netpbm pngcheck
  # the viewers the vector drivers' output is checked in (tests/drivers_vector/viewers_test.cpp)
  mupdf-tools ghostscript chromium
  cups-filters libcups2-dev
  # the outside check on the reference tracer (tests/pov/pov_export_test.cpp; required in CI)
  povray
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-deps: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "setup-deps: all packages present" >&2
