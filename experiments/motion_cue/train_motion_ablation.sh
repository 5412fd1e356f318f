#!/usr/bin/env bash
# Does a motion cue help avoidance? (An ablation: the same transfer with and without it.)
# Resumable (run again to continue), one thread:
#   pretrained_motion  static pretraining with --motion-cue, 500k steps (budget 90 min)
#   c_motion           it, fine-tuned with the APF + TTC reward, --motion-cue (budget 60 min)
# then eval-avoid on env1 and env2 (100 episodes each) of c_motion beside the shipped
# c_transfer (no cue, same recipe): OUT/avoid/ holds the table, the CSVs and the chart.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-runs/train}
init=${INIT:-models/pretrained_motion_checkpoint.pt}  # committed: skip the pretraining
mkdir -p "$out"
if [ ! -f "$init" ]; then
  bin/cae-explore train pretrain --world worlds/train_static.yaml --out "$out/pretrained_motion" \
    --steps 500000 --seed 0 --motion-cue --max-minutes 90 --no-progress \
    >> "$out/pretrained_motion.log" 2>&1
  init="$out/pretrained_motion/checkpoint.pt"
fi
bin/cae-explore train transfer --init "$init" \
  --world worlds/train_dynamic.yaml --reward transfer --out "$out/c_motion" --steps 240000 \
  --seed 3 --motion-cue --max-minutes 60 --no-progress >> "$out/c_motion.log" 2>&1
bin/cae-explore eval-avoid experiments/transfer_recipes/models/c_transfer.npz "$out/c_motion/actor.npz" --episodes 100 \
  --out "$out/avoid"
