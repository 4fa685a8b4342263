#!/usr/bin/env bash
# The main job: set-up (scripts/setup.sh), then an interaction from a sentence.
#   bash scripts/generate.sh "one person waves, the other waves back" [out_dir]
# Writes into out_dir (default ./out): interaction.json and interaction_person{1,2}.bvh (hitmm
# generate), interaction.blend (two characters animated by the Blender add-on) and preview.png
# (6 frames side by side; person 1 red, person 2 blue). Frames count from 0 at 30 fps, in the
# files, the .blend's timeline and the preview alike; scripts/edit.sh then changes a stretch.
# Environment: HITMM_SECONDS (default: the model decides), HITMM_SEED (default 0),
# HITMM_MODEL_DIR (default models/default), HITMM_BUILD_DIR (default build),
# HITMM_SKIP_SETUP=1 skips scripts/setup.sh (when it has run already).
set -euo pipefail
# shellcheck source=scripts/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
text=${1:-"one person waves, the other waves back"}
out=${2:-$here/out}
setup
mkdir -p "$out" && out=$(cd "$out" && pwd)
args=(--text "$text" --seed "${HITMM_SEED:-0}" ${HITMM_SECONDS:+--seconds "$HITMM_SECONDS"})
"$hitmm" generate "${args[@]}" --out "$out/interaction.json"
"$hitmm" generate "${args[@]}" --out "$out/interaction.bvh"   # same seed: the same interaction
blender_scene "$out/interaction.json" "$out/interaction.blend" "$out/preview.png"
cat <<MSG

"$text":
  $out/interaction.json          both persons (hitmm JSON: joints, rotations, contacts)
  $out/interaction_person1.bvh   person 1 (BVH)
  $out/interaction_person2.bvh   person 2 (BVH)
  $out/interaction.blend         Blender scene: two rigged characters animated, camera, floor
  $out/preview.png               filmstrip: 6 frames across it (person 1 red, person 2 blue)
Edit frames [FROM, TO): bash scripts/edit.sh "the second person jumps" FROM TO [both|first|second] "$out"
MSG
