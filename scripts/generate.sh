#!/usr/bin/env bash
# The main job: set-up (scripts/setup.sh), then an interaction from a sentence.
#   bash scripts/generate.sh "one person waves, the other waves back" [out_dir]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${HITMM_BUILD_DIR:-$here/build}
text=${1:-"one person waves, the other waves back"}
out=${2:-$here/out}
bash "$here/scripts/setup.sh"
hitmm="$build_dir/hitmm"
if "$hitmm" --help | grep -q '^ *generate'; then
  exec "$hitmm" generate --text "$text" --out "$out/interaction.json"
fi
cat <<MSG

hitmm cannot generate "$text" yet: this version has no trained model and no generation
pipeline (the samplers and the transformers' training are still to come). What works today is
the motion layer, the data and the tokenizer's training; as a demonstration, the real two-person
CMU capture in data/cmu is converted into an Interaction (JSON, one BVH per person,
InterHuman-format .npy):

MSG
"$hitmm" convert "$here/data/cmu/20_07.bvh" "$here/data/cmu/21_07.bvh" --out "$out" --name cmu_20_21_07 \
  --text "two soldiers march side by side"
