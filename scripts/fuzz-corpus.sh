#!/usr/bin/env bash
# Regenerates the seed corpora fuzz/corpus/<target>/ of the libFuzzer targets (docs/fuzzing.md):
#   forest_fuzz: a forest of every sample (samples/*.json), flat and phong, at depth 1, at
#     depth 2 and at depth 1 with a coarse tolerance (the molecule at depth 1 only), built by
#     build/catoptric in the version it writes (none over FUZZ_MAX_LEN, 64 KB);
#   scene_fuzz: every sample and its flat and phong variants;
#   structure_fuzz (once the importer's branch is merged): the sample structures, small XYZ/SDF.
# Each is merged (-merge=1: the smallest set of inputs with the same coverage) with the corpus
# already there, so inputs found by long runs and forests of older versions the reader still
# accepts stay as long as they cover something the others do not. Files named fixture-* (the
# hand-built forests of tests/fixtures: explicit Coons meshes, holes) and regress-* (inputs that
# crashed once; each has a named test) are always kept. Usage: scripts/fuzz-corpus.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
targets=("$@")
max_len=${FUZZ_MAX_LEN:-65536}  # scripts/fuzz.sh's -max_len: longer inputs would be cut
[ ${#targets[@]} -gt 0 ] || targets=(forest_fuzz scene_fuzz)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
[ -x build/catoptric ] || { [ -f build/CMakeCache.txt ] || bash scripts/build.sh; cmake --build build --target catoptric --parallel 2; }
FUZZ_CMAKE_ARGS=-DCATOPTRIC_FUZZ_DRAW=ON bash scripts/fuzz-build.sh "${targets[@]}" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A sample as a flat or a phong scene (the phong terms added, or dropped for flat).
variant() {
  python3 - "$1" "$2" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
if sys.argv[2] == 'phong':
    scene['shading'] = 'phong'
    scene.setdefault('ambient', 0.1)
    scene.setdefault('lights', [{'direction': [1, 2, 3], 'color': [0.9, 0.9, 0.85]},
                                {'direction': [-2, 0.5, 1], 'color': [0.2, 0.2, 0.3]}])
    for s in scene['spheres']:
        s.setdefault('diffuse', 0.8), s.setdefault('specular', 0.5), s.setdefault('shininess', 30)
else:
    scene['shading'] = 'flat'
    for k in ('ambient', 'lights'):
        scene.pop(k, None)
    for s in scene['spheres']:
        for k in ('diffuse', 'specular', 'shininess'):
            s.pop(k, None)
json.dump(scene, sys.stdout, indent=1)
PY
}

seed_scenes() {
  mkdir -p "$work/scenes"
  for f in samples/*.json; do
    name=$(basename "$f" .json)
    cp "$f" "$work/scenes/$name.json"
    for shading in flat phong; do variant "$f" "$shading" >"$work/scenes/$name-$shading.json"; done
  done
}

seed_forests() {
  mkdir -p "$work/forest_fuzz"
  for f in "$work"/scenes/*-flat.json "$work"/scenes/*-phong.json; do
    name=$(basename "$f" .json)
    # depth:options:name suffix. Phong forests are built at a coarser tolerance: at the
    # default one their colour meshes make files of 50-600 KB, too slow to fuzz.
    case $name in
      *-flat) builds=("1::-d1" "2::-d2" "1:--tol 0.01:-d1-coarse") ;;
      *) builds=("1:--tol 0.004:-d1" "2:--tol 0.004:-d2" "1:--tol 0.01:-d1-coarse") ;;
    esac
    case $name in molecule-*) unset 'builds[1]' ;; esac
    for b in "${builds[@]}"; do
      IFS=: read -r depth opts suffix <<<"$b"
      out=$work/forest_fuzz/$name$suffix.cpf
      # shellcheck disable=SC2086
      if build/catoptric build "$f" --depth "$depth" $opts --threads 2 -q -o "$out"; then
        version=$(od -An -tu4 -j8 -N4 "$out" | tr -d ' ')
        if [ "$(stat -c %s "$out")" -gt "$max_len" ]; then
          echo "fuzz-corpus: $name$suffix is over $max_len bytes, left out" >&2
          rm "$out"
        else
          mv "$out" "${out%.cpf}-v$version.cpf"
        fi
      else
        echo "fuzz-corpus: building $name at depth $depth failed, left out" >&2
      fi
    done
  done
}

# structure_fuzz (fuzz/structure_fuzz.cpp, from the importer's branch): its first byte picks the
# format (0 PDB, 1 mmCIF, 2 XYZ, 3 SDF; with the top bit set, the rest is gzip-compressed), the
# rest is the file: the sample structures and a water molecule in each small-molecule format,
# plain and compressed.
seed_structures() {
  mkdir -p "$work/structure_fuzz"
  for f in samples/*.pdb samples/*.cif; do
    [ -f "$f" ] || continue
    case $f in *.pdb) b='\x00' ;; *) b='\x01' ;; esac
    { printf "$b"; cat "$f"; } >"$work/structure_fuzz/$(basename "$f")"
  done
  printf '\x023\nwater\nO 0 0 0\nH 0.757 0.586 0\nH -0.757 0.586 0\n' >"$work/structure_fuzz/water.xyz"
  printf '\x03water\n  catoptric\n\n  3  2  0  0  0  0  0  0  0  0999 V2000\n%s\n%s\n%s\n%s\n%s\nM  END\n$$$$\n' \
    '    0.0000    0.0000    0.0000 O   0  0  0  0  0  0  0  0  0  0  0  0' \
    '    0.7570    0.5860    0.0000 H   0  0  0  0  0  0  0  0  0  0  0  0' \
    '   -0.7570    0.5860    0.0000 H   0  0  0  0  0  0  0  0  0  0  0  0' \
    '  1  2  1  0' '  1  3  1  0' >"$work/structure_fuzz/water.sdf"
  # Compressed inputs: the format byte with its top bit set, then the file gzip-compressed.
  { printf '\x82'; tail -c +2 "$work/structure_fuzz/water.xyz" | gzip -n9c; } >"$work/structure_fuzz/water.xyz.gz"
  { printf '\x83'; tail -c +2 "$work/structure_fuzz/water.sdf" | gzip -n9c; } >"$work/structure_fuzz/water.sdf.gz"
}

# Merges the seeds of $1 with its corpus into a fresh minimal corpus, naming each input after
# the seed it came from where there is one (libFuzzer names merged files by their SHA-1).
merge() {
  local t=$1 seeds=$2 dir=fuzz/corpus/$1
  mkdir -p "$dir" "$work/merged-$t" "$work/keep-$t"
  find "$dir" -maxdepth 1 \( -name 'fixture-*' -o -name 'regress-*' \) -exec cp {} "$work/keep-$t/" \;
  "build-fuzz/$t" -merge=1 -rss_limit_mb=2048 "$work/merged-$t" "$work/keep-$t" "$dir" "$seeds" \
    >"$work/merge-$t.log" 2>&1 || { tail -20 "$work/merge-$t.log"; exit 1; }
  python3 - "$work/merged-$t" "$work/keep-$t" "$dir" "$seeds" <<'PY'
import hashlib, os, shutil, sys
merged, sources = sys.argv[1], sys.argv[2:]
names = {}
for d in sources:
    for n in sorted(os.listdir(d)):
        names.setdefault(hashlib.sha1(open(os.path.join(d, n), 'rb').read()).hexdigest(), n)
for n in os.listdir(merged):
    if n in names and names[n] != n:
        os.replace(os.path.join(merged, n), os.path.join(merged, names[n]))
PY
  cp "$work/keep-$t/"* "$work/merged-$t/" 2>/dev/null || true
  rm -rf "$dir"
  mv "$work/merged-$t" "$dir"
  echo "fuzz-corpus: $t: $(ls "$dir" | wc -l) inputs, $(du -sk "$dir" | cut -f1) KB ($(grep -o 'MERGE-OUTER: [0-9]* new files.*' "$work/merge-$t.log" | tail -1))"
}

seed_scenes
for t in "${targets[@]}"; do
  case $t in
    forest_fuzz) seed_forests; merge forest_fuzz "$work/forest_fuzz" ;;
    scene_fuzz) merge scene_fuzz "$work/scenes" ;;
    structure_fuzz) seed_structures; merge structure_fuzz "$work/structure_fuzz" ;;
    *) echo "fuzz-corpus: no seeds for $t (its corpus is merged as it is)" >&2
       mkdir -p "$work/none"; merge "$t" "$work/none" ;;
  esac
done
