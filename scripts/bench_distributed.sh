#!/usr/bin/env bash
# Scaling of data-parallel training on this machine: the same tokenizer and TMT training run as
# 1 process (all cores) and as 2 processes on loopback (the cores split between them), same global
# batch; prints the throughput of each and writes bench/results/distributed.json.
#   bash scripts/bench_distributed.sh [data_dir]     (default: ./work/data, made by prepare_data.sh)
# Needs an idle machine for figures worth keeping. HITMM_BENCH_STEPS (default 40) timed steps.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
hitmm=${HITMM_BIN:-$here/build/hitmm}
data=${1:-$here/work/data}
steps=${HITMM_BENCH_STEPS:-40}
cores=$(nproc)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMP_WAIT_POLICY=PASSIVE
[ -f "$data/synth/train.txt" ] || bash "$here/scripts/prepare_data.sh" "$data" > /dev/null

# rate <stage> <ranks> <out>: items/s from rank 0's summary line ("... (R windows/s)").
rate() {
  local stage=$1 ranks=$2 out=$3 port=$((29600 + RANDOM % 300)) pids=() r
  local threads=$(( cores / ranks > 0 ? cores / ranks : 1 ))
  local args
  if [ "$stage" = tokenizer ]; then
    args=(train tokenizer --config default --data "$data/synth" --out "$out" --steps "$steps" --batch 64
          --window 64 --warmup 5 --eval-every 100000 --eval-clips 1 --checkpoint-every 100000 --quiet)
  else
    mkdir -p "$out"
    cp "$here/models/default/tokenizer.ckpt" "$out/"
    args=(train tmt --config default --data "$data/synth" --model "$out" --steps "$steps" --batch 64
          --warmup 5 --checkpoint-every 100000 --quiet)
  fi
  for r in $(seq 1 $((ranks - 1))); do
    RANK=$r WORLD_SIZE=$ranks MASTER_PORT=$port HITMM_NUM_THREADS=$threads "$hitmm" "${args[@]}" > /dev/null &
    pids+=($!)
  done
  RANK=0 WORLD_SIZE=$ranks MASTER_PORT=$port HITMM_NUM_THREADS=$threads "$hitmm" "${args[@]}" > "$tmp/out.txt"
  for p in "${pids[@]}"; do wait "$p"; done
  sed -n 's/.*(\([0-9.e+]*\) \(windows\|sequences\)\/s).*/\1/p' "$tmp/out.txt" | head -1
}

tok1=$(rate tokenizer 1 "$tmp/t1"); tok2=$(rate tokenizer 2 "$tmp/t2")
tmt1=$(rate tmt 1 "$tmp/m1"); tmt2=$(rate tmt 2 "$tmp/m2")
echo "tokenizer (default config, batch 64 x 64 frames): 1 process $tok1 windows/s, 2 processes $tok2 windows/s"
echo "TMT (default config, batch 64): 1 process $tmt1 sequences/s, 2 processes $tmt2 sequences/s"
mkdir -p "$here/bench/results"
cat > "$here/bench/results/distributed.json.tmp" <<JSON
{
  "benchmark": "distributed",
  "command": "bash scripts/bench_distributed.sh",
  "machine": {"cores": $cores, "cpu": "$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"},
  "steps": $steps,
  "note": "1 process uses all cores; 2 processes on loopback split them (HITMM_NUM_THREADS = cores / 2); same global batch",
  "tokenizer_windows_per_second": {"1": $tok1, "2": $tok2},
  "tmt_sequences_per_second": {"1": $tmt1, "2": $tmt2}
}
JSON
mv "$here/bench/results/distributed.json.tmp" "$here/bench/results/distributed.json"
"$hitmm" bench summary --out "$here/bench/results" > /dev/null
echo "wrote bench/results/distributed.json"
