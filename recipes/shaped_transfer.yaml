# The motion-cue pretrained model transferred with the shaped reward (potential-based
# progress and repulsion, TTC zones from the relative speed, 0.1 a step, 50 at a time-out;
# rewards.py), the reward the audit ranks (tools/reward_audit.py), with TD3 batches of 256
# and exploration noise 0.1: the same steps for every seed (60k, about 25 min on one core),
# snapshots every 20k scored on env1 and env2's validation seeds.
#   bin/cae-explore sweep recipes/shaped_transfer.yaml --out runs/sweeps/shaped_transfer
stage: transfer
train:
  world: worlds/train_dynamic.yaml
  init: models/pretrained_motion_checkpoint.pt
  reward: shaped
  steps: 60000
  max_minutes: 45
  motion_cue: true
  motion_lag: 0.1
  time_penalty: 0.1
  timeout_penalty: 50
  ttc_zone_speed: relative
  exploration_noise: 0.1
  k_att: 10
  batch_size: 256
  snapshot_every: 20000
seeds: [0, 1, 2]
evaluate:
  episodes: 50
  snapshots: true
