# people_shaped's recipe (../people_shaped/recipe.yaml) with the training world's walkers
# at 0.3 of their speed at first, at their own after 40k of the 60k steps.
#   tools/env.sh python experiments/people_curriculum/curriculum_transfer.py \
#       experiments/people_curriculum/recipe.yaml --seed S --out runs/curriculum/seedS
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
  speed_start: 0.3
  speed_ramp: 40000
