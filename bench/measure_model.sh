#!/usr/bin/env bash
# Every figure the README gives for a model, with the commands that make them: run after
# retraining, then copy the figures from bench/results/ into the README.
#   bash bench/measure_model.sh [part ...]     parts: eval edits norefine phrasing contacts modifiers
#                                              speed sequence refine (default: all, in that order)
# Environment: HITMM_BIN (default build/hitmm), HITMM_DATA (default work/data/synth, made by
# scripts/prepare_data.sh), HITMM_MODEL_DIR (default: the bundled model). Each part takes minutes to
# half an hour on a 2-core CPU; `eval` is the longest. Each model call runs on one thread
# (HITMM_NUM_THREADS=1 by default here), so two parts can run at once on two cores.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
hitmm=${HITMM_BIN:-$here/build/hitmm}
data=${HITMM_DATA:-$here/work/data/synth}
out=bench/results
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE} HITMM_NUM_THREADS=${HITMM_NUM_THREADS:-1}
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(eval edits norefine phrasing contacts modifiers speed sequence refine)
[ -d "$data" ] || { echo "measure_model.sh: no data in $data (run scripts/prepare_data.sh)" >&2; exit 2; }

grade=(--data "$data" --max-clips 160)
for part in "${parts[@]}"; do
  echo "== $part ($(date -u +%H:%M))"
  case "$part" in
    eval)  # the main tables, interaction and edit accuracy, sequences: with the contact refinement
      "$hitmm" eval "${grade[@]}" --repetitions 5 --mm-texts 20 --mm-generations 10 --edit-clips 30 --sequence-clips 96 \
        --edit-repetitions 2 --edit-accuracy-clips 0 --out $out/eval ;;
    edits)  # the edit-accuracy table on 144 clips (32 move a rate by a tenth between runs)
      "$hitmm" eval "${grade[@]}" --repetitions 1 --mm-texts 0 --edit-clips 0 --sequence-clips 0 \
        --edit-accuracy-clips 160 --out $out/edit_accuracy ;;
    norefine)  # the same generations without the refinement (the issue's "without" bars)
      "$hitmm" eval "${grade[@]}" --repetitions 5 --mm-texts 0 --edit-clips 0 --sequence-clips 0 \
        --edit-accuracy-clips 0 --no-refine --out $out/eval_no_refine ;;
    phrasing)  # the held-out captions of the same clips, with and without WordNet (against `eval`)
      for wn in "" --no-wordnet; do
        "$hitmm" eval "${grade[@]}" --split test_phrasing --repetitions 5 --mm-texts 0 --edit-clips 0 \
          --sequence-clips 0 --edit-accuracy-clips 0 $wn --out $out/eval_phrasing${wn:+_no_wordnet}
      done
      "$hitmm" bench readings --data "$data" --out $out  # the text side alone: captions nearest their kind
      ;;
    contacts)
      "$hitmm" bench contacts --data "$data" --seeds 0-9 --out $out
      "$hitmm" bench contacts --data "$data" --seeds 0-9 --no-refine --out $out/no_refine ;;
    modifiers)
      "$hitmm" bench modifiers --data "$data" --out $out
      "$hitmm" bench modifiers --data "$data" --split test_phrasing --out $out/phrasing ;;
    speed)
      "$hitmm" bench generate --model "${HITMM_MODEL_DIR:-models/default}" --config paper --repeats 10 --out $out
      "$hitmm" bench wordnet --out $out ;;
    sequence) "$hitmm" bench sequence --out $out ;;
    refine) "$hitmm" bench refine --out $out ;;
    *) echo "measure_model.sh: unknown part '$part' (eval edits norefine phrasing contacts modifiers speed sequence refine)" >&2
       exit 2 ;;
  esac
done
echo "== done ($(date -u +%H:%M))"
