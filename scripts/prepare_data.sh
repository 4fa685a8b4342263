#!/usr/bin/env bash
# Makes the training data of the bundled model: the procedural two-person dataset and the real CMU
# split, both in the InterHuman layout. Deterministic; skips what exists.
#   bash scripts/prepare_data.sh [data_dir]      (default: data_dir = ./work/data)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
hitmm=${HITMM_BIN:-$here/build/hitmm}
data=${1:-$here/work/data}
clips=${HITMM_SYNTH_CLIPS:-8000}
seed=${HITMM_SYNTH_SEED:-1}

if [ ! -f "$data/synth/test.txt" ]; then
  "$hitmm" synth --out "$data/synth" --clips "$clips" --seed "$seed"
fi
"$hitmm" data stats "$data/synth" --check > "$data/synth_stats.txt"
tail -6 "$data/synth_stats.txt"

if [ ! -f "$data/cmu/test.txt" ]; then
  for split in train test; do
    "$hitmm" convert "$here/data/cmu/20_07.bvh" "$here/data/cmu/21_07.bvh" --out "$data/cmu" \
      --name cmu_20_21_07 --split "$split" --text "two soldiers march side by side" \
      --caption "Two people march side by side like soldiers." \
      --caption "The first person marches forward, and the second marches in step beside them." \
      --caption "Both people walk forward in a military march, one beside the other." > /dev/null
  done
  : > "$data/cmu/val.txt"
fi
echo "data ready in $data (synth: $clips clips, seed $seed; cmu: 1 real pair)"
