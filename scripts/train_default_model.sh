#!/usr/bin/env bash
# Trains every stage of the bundled default model on this CPU, resumably, then copies the stage
# files (not the training states) into models/default. Run it again after an interruption: each
# stage resumes from its last checkpoint, finished stages are skipped.
#   bash scripts/train_default_model.sh [work_dir]     (default: ./work)
# Wall-time caps (minutes) per stage, generous so that the steps finish on a loaded 2-core machine: HITMM_MIN_TOKENIZER, HITMM_MIN_TMT, HITMM_MIN_TRT,
# HITMM_MIN_LENGTH, HITMM_MIN_TMT_TUNE (the TMT's second schedule), HITMM_MIN_TMT_SPLICE (its third),
# HITMM_MIN_EVALUATOR.
# The recipe (data seed, configs, steps, times) lands in the model's manifest. To go on with a run
# on another machine: bash scripts/training_state.sh save, commit training_state/, run this again.
# The generator stages run as HITMM_RANKS data-parallel processes of one thread each (default: one
# per core), which trains faster on a small CPU than one multi-threaded process.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
hitmm=${HITMM_BIN:-$here/build/hitmm}
work=${1:-$here/work}
data=$work/data
run=$work/model
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}

bash "$here/scripts/prepare_data.sh" "$data"
# A run saved on another machine (scripts/training_state.sh save, committed) goes on from there.
if [ ! -d "$run" ] && [ -d "$here/training_state" ]; then
  bash "$here/scripts/training_state.sh" restore "$work"
fi
mkdir -p "$run"
sets=(--data "$data/synth" --data "$data/cmu")
note="data: hitmm synth --clips ${HITMM_SYNTH_CLIPS:-8000} --seed ${HITMM_SYNTH_SEED:-1} + CMU 20_07/21_07"

ranks=${HITMM_RANKS:-$(nproc 2>/dev/null || echo 1)}
on_ranks() {  # hitmm arguments...: one process per rank, each single-threaded when there are several
  local port=$((29500 + RANDOM % 400)) pids=() r
  for r in $(seq 1 $((ranks - 1))); do
    RANK=$r WORLD_SIZE=$ranks MASTER_PORT=$port HITMM_NUM_THREADS=1 "$hitmm" "$@" --quiet &
    pids+=($!)
  done
  RANK=0 WORLD_SIZE=$ranks MASTER_PORT=$port HITMM_NUM_THREADS=$(( ranks > 1 ? 1 : $(nproc 2>/dev/null || echo 1) )) "$hitmm" "$@"
  for r in "${pids[@]}"; do wait "$r"; done
}
if [ ! -f "$run/tokenizer.ckpt" ]; then
  # One process: the same recipe on two ranks ended at 32.7 mm against 26.0 (weights 0.01 each; tokenizer_loss_weights.md).
  "$hitmm" train tokenizer --config default "${sets[@]}" --eval-data "$data/cmu" --out "$run/tokenizer_run" \
    --steps 4600 --batch 128 --lr 1e-3 --warmup 300 --eval-every 1000 --eval-clips 100 \
    --max-minutes "${HITMM_MIN_TOKENIZER:-240}" --resume
  cp "$run/tokenizer_run/tokenizer.ckpt" "$run/tokenizer.ckpt"
  cp "$run/tokenizer_run/tokenizer_eval.json" "$run/tokenizer_eval.json"
fi
stage() {  # stage name, output file, options...
  local name=$1 out=$2
  shift 2
  [ -f "$run/$out" ] && return 0
  on_ranks train "$name" "${sets[@]}" --model "$run" --note "$note" --resume "$@"
}
# Whole clips (--crop-tokens 0): generation asks for up to 10 s, so every position is trained.
# A fifth of the samples is masked as an edit masks (one contiguous region, --region-masks), so
# that regenerating a stretch with a new text is trained as well as generation.
stage tmt tmt.ckpt --steps 8000 --batch 64 --lr 8e-4 --warmup 200 --crop-tokens 0 --checkpoint-every 250 \
  --region-masks 0.2 \
  --max-minutes "${HITMM_MIN_TMT:-240}"
# The default TRT config fills residual layers 1-2 only (bench/results/trt_layers.md).
stage trt trt.ckpt --steps 4000 --batch 64 --lr 6e-4 --warmup 200 --crop-tokens 0 --checkpoint-every 250 \
  --max-minutes "${HITMM_MIN_TRT:-50}"
stage length length.ckpt --steps 3000 --batch 128 --lr 1e-3 --warmup 100 --max-minutes "${HITMM_MIN_LENGTH:-15}"
# The evaluator that `hitmm eval` grades with (before the second schedule, so that the first
# schedule's model can be graded while the second trains): its own seed and architecture (GRUs, not the
# generator's transformer); its steps, seed and data are kept in the file's metadata.
if [ ! -f "$run/evaluator.ckpt" ]; then
  "$hitmm" train evaluator "${sets[@]}" --out "$run/evaluator.ckpt" --steps 1600 --batch 64 --lr 1e-3 \
    --seed 7 --max-minutes "${HITMM_MIN_EVALUATOR:-20}"
fi

# Then a second TMT schedule from the first one's weights (--init), its text encoder kept
# (--freeze-text) so the TRT and the estimators above stay valid for it. Clips are mirrored only
# when a caption names a side (--mirror sided, the default): the first schedule of the bundled model
# was trained with every clip mirrored, and raised the left hands for a handshake (6 of 6 seeds at 6 s).
tuned=$work/model_tuned
if [ ! -f "$tuned/tmt.ckpt" ]; then
  mkdir -p "$tuned"
  for f in tokenizer.ckpt trt.ckpt length.ckpt placement.ckpt recipe.json; do cp "$run/$f" "$tuned/$f"; done
  on_ranks train tmt "${sets[@]}" --model "$tuned" --init "$run" --freeze-text --note "$note" --resume \
    --steps 3000 --batch 64 --lr 4e-4 --warmup 200 --crop-tokens 0 --checkpoint-every 250 --region-masks 0.2 \
    --max-minutes "${HITMM_MIN_TMT_TUNE:-120}"
fi
# A third schedule from the second one (--init, text kept): 2,000 steps in which 15% of the samples
# follow or precede another sample's tokens, masked in their own part (--splice-masks), as an edit
# with a new text or a sequence's next segment meets motion of another kind: edits of both persons
# at the end of a clip acted 0.71x as often as whole generations after 600 steps without them,
# 0.94x with them (bench/results/history.md, session 9).
spliced=$work/model_spliced
if [ ! -f "$spliced/tmt.ckpt" ]; then
  mkdir -p "$spliced"
  for f in tokenizer.ckpt trt.ckpt length.ckpt placement.ckpt recipe.json; do cp "$tuned/$f" "$spliced/$f"; done
  on_ranks train tmt "${sets[@]}" --model "$spliced" --init "$tuned" --freeze-text --note "$note" --resume \
    --steps 2000 --batch 64 --lr 2e-4 --warmup 100 --crop-tokens 0 --checkpoint-every 250 --region-masks 0.2 \
    --splice-masks 0.15 --max-minutes "${HITMM_MIN_TMT_SPLICE:-60}"
fi
mkdir -p "$here/models/default"
for f in manifest.json tokenizer.ckpt text_encoder.pt tmt.ckpt trt.ckpt length.ckpt placement.ckpt recipe.json; do
  cp "$spliced/$f" "$here/models/default/$f"
done
cp "$run/evaluator.ckpt" "$run/tokenizer_eval.json" "$here/models/default/"
du -sh "$here/models/default"
echo "default model written to $here/models/default"
