#!/usr/bin/env bash
# Does a per-step time cost stop the transfer from learning to freeze? The shipped (c) and
# the motion-cue (c) both drifted toward timeouts as their transfers went on. Same recipe
# as experiments/transfer_recipes/models/c_transfer.md (init, world, seed 3, 60-min budget) with --time-penalty
# PENALTY (default 0.1), then eval-avoid on env1 and env2 (100 episodes each) beside
# c_transfer. Resumable (run again to continue), one thread.
#   PENALTY=0.3 NAME=c_time3 experiments/time_cost/train_time_penalty.sh   -> OUT/NAME, OUT/avoid_NAME
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-runs/train}
penalty=${PENALTY:-0.1}
name=${NAME:-c_time}
mkdir -p "$out"
bin/cae-explore train transfer --init models/pretrained_checkpoint.pt \
  --world worlds/train_dynamic.yaml --reward transfer --out "$out/$name" --steps 240000 \
  --seed 3 --time-penalty "$penalty" --max-minutes 60 --no-progress >> "$out/$name.log" 2>&1
bin/cae-explore eval-avoid experiments/transfer_recipes/models/c_transfer.npz "$out/$name/actor.npz" --episodes 100 \
  --out "$out/avoid_$name"
