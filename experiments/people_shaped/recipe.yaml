# The motion-cue pretrained model transferred with the shaped reward (potential-based
# progress and repulsion, TTC zones from the relative speed, 0.1 a step, 50 at a time-out;
# rewards.py), the policy also seeing the laser tracker's 4 nearest people (observation.
# people: 4; zero weights on them at the start, so it starts as the pretrained model
# drives), TD3 batches of 256, exploration noise 0.1, the same 60k steps for every seed,
# snapshots every 20k scored on env1 and env2's validation seeds.
#   bin/cae-explore sweep recipes/people_shaped.yaml --out runs/sweeps/people_shaped
stage: transfer
train:
  world: worlds/train_dynamic.yaml
  init: models/pretrained_motion_checkpoint.pt
  reward: shaped
  steps: 60000
  max_minutes: 45
  motion_cue: true
  motion_lag: 0.1
  people: 4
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
