# people_shaped's recipe (../people_shaped/recipe.yaml) with the actor's loss anchored on
# the pretrained actor's action (TD3+BC's form, alpha 2.5 as there).
#   tools/env.sh python experiments/anchored_transfer/anchored_transfer.py \
#       experiments/anchored_transfer/recipe.yaml --seed S --out runs/anchored/seedS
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
  anchor_alpha: 2.5
