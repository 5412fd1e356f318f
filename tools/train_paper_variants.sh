#!/usr/bin/env bash
# The paper's training runs, resumable (run again to continue), one thread each:
#   pretrained  static pretraining on random static worlds            (budget 90 min)
#   a_scratch   from scratch, transfer reward, worlds with people      (budget 60 min)
#   b_static    pretrained, fine-tuned with the original reward        (budget 60 min)
#   c_transfer  pretrained, fine-tuned with the APF + TTC reward       (budget 60 min)
# The three transfers run two at a time on this 2-core machine. Steps are sized to the
# budgets at the ~95 steps/s measured here (one TD3 update per step).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-runs/train}
init=${INIT:-models/pretrained_checkpoint.pt}
mkdir -p "$out"
if [ ! -f "$init" ]; then
  bin/cae-explore train pretrain --world worlds/train_static.yaml --out "$out/pretrained" \
    --steps 450000 --seed 0 --no-progress > "$out/pretrained.log" 2>&1
  init="$out/pretrained/checkpoint.pt"
fi
bin/cae-explore train pretrain --world worlds/train_dynamic.yaml --reward transfer \
  --out "$out/a_scratch" --steps 330000 --seed 1 --no-progress > "$out/a_scratch.log" 2>&1 &
bin/cae-explore train transfer --init "$init" --world worlds/train_dynamic.yaml --reward static \
  --out "$out/b_static" --steps 330000 --seed 2 --no-progress > "$out/b_static.log" 2>&1 &
wait
bin/cae-explore train transfer --init "$init" --world worlds/train_dynamic.yaml \
  --reward transfer --out "$out/c_transfer" --steps 330000 --seed 3 --no-progress \
  > "$out/c_transfer.log" 2>&1
bin/cae-explore plot-training a=$out/a_scratch b=$out/b_static c=$out/c_transfer \
  --out "$out/reward_curves.png"
