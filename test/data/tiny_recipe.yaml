# A sweep small enough for a test: 300 steps of static pretraining x 3 seeds, each scored
# on 2 short validation episodes per scene.
stage: pretrain
train:
  world: worlds/train_static.yaml
  steps: 300
  snapshot_every: 150
grid:
  exploration_noise: [0.2]
seeds: [0, 1, 2]
evaluate:
  episodes: 2
  max_steps: 50
  snapshots: true
