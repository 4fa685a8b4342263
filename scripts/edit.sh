#!/usr/bin/env bash
# Regenerates frames [FROM, TO) of out_dir/interaction.json (written by scripts/generate.sh)
# from a new sentence, the persons not chosen kept as they were (frames count from 0 at 30 fps,
# as in the .blend's timeline and the previews):
#   bash scripts/edit.sh "the second person jumps" 30 90 [both|first|second] [out_dir]
# Writes into out_dir (default ./out): edited.json, edited_person{1,2}.bvh (hitmm edit),
# edited.blend (the original as the first take, the edit as a pending take made from it: Accept
# or Revert in the add-on's panel) and edited_preview.png (6 frames of [FROM, TO): before above,
# after below).
# Environment: HITMM_SEED (default 0), HITMM_MODEL_DIR (default models/default),
# HITMM_BUILD_DIR (default build), HITMM_SKIP_SETUP=1 skips scripts/setup.sh.
set -euo pipefail
# shellcheck source=scripts/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
[ $# -ge 3 ] || fail 'usage: bash scripts/edit.sh "<sentence>" FROM TO [both|first|second] [out_dir]'
text=$1 from=$2 to=$3 persons=${4:-both} out=${5:-$here/out}
[ -f "$out/interaction.json" ] || fail "no $out/interaction.json: run scripts/generate.sh first"
setup
out=$(cd "$out" && pwd)
args=(--in "$out/interaction.json" --text "$text" --from "$from" --to "$to" --persons "$persons"
      --seed "${HITMM_SEED:-0}")
"$hitmm" edit "${args[@]}" --out "$out/edited.json"
"$hitmm" edit "${args[@]}" --out "$out/edited.bvh"   # same seed: the same edit
blender_scene "$out/edited.json" "$out/edited.blend" "$out/edited_preview.png" \
  --base "$out/interaction.json" --from "$from" --to "$to" --persons "$persons"
cat <<MSG

"$text" over frames [$from, $to) ($persons):
  $out/edited.json          both persons after the edit (hitmm JSON)
  $out/edited_person1.bvh   person 1 (BVH)
  $out/edited_person2.bvh   person 2 (BVH)
  $out/edited.blend         Blender scene: the original take and the edit as a pending take
  $out/edited_preview.png   6 frames of [$from, $to): before (top), after (bottom)
MSG
