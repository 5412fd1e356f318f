# The paper's variant (a): from scratch on worlds with people, with the transfer reward,
# 240k steps within 60 min (the shipped a_scratch was seed 1's run, stopped at 140k steps).
#   bin/cae-explore sweep recipes/paper_scratch.yaml --out runs/sweeps/paper_scratch
stage: pretrain
train:
  world: worlds/train_dynamic.yaml
  reward: transfer
  steps: 240000
  max_minutes: 60
seeds: [0, 1, 2]
evaluate:
  episodes: 50
