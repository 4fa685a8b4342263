#!/usr/bin/env bash
# Keeps a training run of scripts/train_default_model.sh across machines: the run takes hours on a
# 2-core CPU, longer than one machine may live.
#   bash scripts/training_state.sh save [work_dir]     run files -> training_state/ (commit it)
#   bash scripts/training_state.sh restore [work_dir]  training_state/ -> run files (before resuming)
#   bash scripts/training_state.sh clear               removes training_state/ (the model is done)
# Only the run folders (work/model, work/model_tuned: stage files, checkpoints with their optimiser
# state, recipe) are kept, not the data: scripts/prepare_data.sh makes it again, bit for bit.
# train_default_model.sh restores by itself when its run folder is missing and a state is here.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
action=${1:-}
work=${2:-$here/work}
state=$here/training_state
runs=(model model_tuned)

case "$action" in
  save)
    found=0
    for r in "${runs[@]}"; do [ -d "$work/$r" ] && found=1; done
    if [ "$found" = 0 ]; then
      echo "training_state.sh: no run folder ($work/model) to save" >&2
      exit 2
    fi
    rm -rf "$state.tmp"
    mkdir -p "$state.tmp"
    for r in "${runs[@]}"; do
      [ -d "$work/$r" ] || continue
      # Temporary files of a checkpoint being written are not a state.
      (cd "$work" && find "$r" -type f ! -name '*.tmp' ! -name '*.tmp.*' ! -name '*.log' -print0 |
        xargs -0 -r cp --parents -t "$state.tmp")
    done
    rm -rf "$state"
    mv "$state.tmp" "$state"
    du -sh "$state"
    echo "saved to $state: commit it to resume on another machine"
    ;;
  restore)
    if [ ! -d "$state" ]; then
      echo "training_state.sh: no saved state in $state" >&2
      exit 2
    fi
    mkdir -p "$work"
    cp -a "$state/." "$work/"
    echo "restored $state into $work"
    ;;
  clear)
    rm -rf "$state"
    echo "removed $state"
    ;;
  *)
    echo "usage: bash scripts/training_state.sh save|restore|clear [work_dir]" >&2
    exit 2
    ;;
esac
