# Model (c) as shipped (models/c_katt10_80k.npz, seed 3's snapshot at 80k steps): the
# motion-cue pretrained model transferred with the APF + TTC reward, TTC zones sized from
# each person's speed relative to the robot, a time cost of 0.1 a step, 10 per metre of
# progress, exploration noise 0.1, 40 min a job. Every 20k steps a snapshot is kept and the
# best on env1 and env2 (validation seeds) is reported; the grid also tries TD3 batches of
# 256 (CleanRL's and SB3's) against the 40 every earlier run used.
#   bin/cae-explore sweep recipes/c_katt10.yaml --out runs/sweeps/c_katt10
stage: transfer
train:
  world: worlds/train_dynamic.yaml
  init: models/pretrained_motion_checkpoint.pt
  reward: transfer
  steps: 240000
  max_minutes: 40
  motion_cue: true
  motion_lag: 0.1
  time_penalty: 0.1
  ttc_zone_speed: relative
  exploration_noise: 0.1
  ttc_costs: [3, 1]
  k_att: 10
  snapshot_every: 20000
grid:
  batch_size: [40, 256]
seeds: [0, 1, 2]
evaluate:
  episodes: 50
  snapshots: true
