#!/usr/bin/env bash
# Does a per-step time cost stop the transfer from learning to freeze? The shipped (c) and
# the motion-cue (c) both drifted toward timeouts as their transfers went on. Same recipe
# as models/c_transfer.md (init, world, seed 3, 60-min budget) with --time-penalty 0.1,
# then eval-avoid on env1 and env2 (100 episodes each) beside c_transfer.
# Resumable (run again to continue), one thread. OUT/avoid_time/ holds table and chart.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-runs/train}
mkdir -p "$out"
bin/cae-explore train transfer --init models/pretrained_checkpoint.pt \
  --world worlds/train_dynamic.yaml --reward transfer --out "$out/c_time" --steps 240000 \
  --seed 3 --time-penalty 0.1 --max-minutes 60 --no-progress >> "$out/c_time.log" 2>&1
bin/cae-explore eval-avoid models/c_transfer.npz "$out/c_time/actor.npz" --episodes 100 \
  --out "$out/avoid_time"
