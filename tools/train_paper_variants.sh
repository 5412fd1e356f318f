#!/usr/bin/env bash
# The paper's training runs, resumable (run again to continue), one thread each:
#   pretrained  static pretraining on random static worlds       450k + 50k steps (budget 90 min)
#   c_transfer  pretrained, fine-tuned with the APF + TTC reward   240k steps (budget 60 min;
#               the shipped run was stopped at 60 min, 140k steps, sharing the cores)
#   a_scratch   from scratch, transfer reward, worlds with people  240k steps (the same; 140k)
#   b_static    pretrained, fine-tuned with the original reward    150k steps (43 min)
# c and a run side by side on a 2-core machine, b after them. The pretraining was
# resumed for its last 50k steps after a fix of the simulated laser (boxes had been seen
# through their near faces); its wall time counts both parts.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-runs/train}
init=${INIT:-models/pretrained_checkpoint.pt}
mkdir -p "$out"
if [ ! -f "$init" ]; then
  bin/cae-explore train pretrain --world worlds/train_static.yaml --out "$out/pretrained" \
    --steps 500000 --seed 0 --no-progress > "$out/pretrained.log" 2>&1
  init="$out/pretrained/checkpoint.pt"
fi
bin/cae-explore train transfer --init "$init" --world worlds/train_dynamic.yaml \
  --reward transfer --out "$out/c_transfer" --steps 240000 --seed 3 --no-progress \
  > "$out/c_transfer.log" 2>&1 &
bin/cae-explore train pretrain --world worlds/train_dynamic.yaml --reward transfer \
  --out "$out/a_scratch" --steps 240000 --seed 1 --no-progress > "$out/a_scratch.log" 2>&1 &
wait
bin/cae-explore train transfer --init "$init" --world worlds/train_dynamic.yaml --reward static \
  --out "$out/b_static" --steps 150000 --seed 2 --no-progress > "$out/b_static.log" 2>&1
bin/cae-explore plot-training a=$out/a_scratch b=$out/b_static c=$out/c_transfer \
  --out "$out/reward_curves.png"
