# The shipped static driver (models/pretrained.npz): TD3 pretrained on random static worlds,
# 500k steps within 90 min a job. The shipped model is seed 0's run of this recipe.
#   bin/cae-explore sweep recipes/pretrained.yaml --out runs/sweeps/pretrained
stage: pretrain
train:
  world: worlds/train_static.yaml
  steps: 500000
  max_minutes: 90
seeds: [0, 1, 2]
evaluate:
  episodes: 50
