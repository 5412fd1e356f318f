# The people-seeing shaped transfer of ../people_shaped/recipe.yaml, trained through the
# laser tracker, the time-to-collision shield and the safety layer (train --shield: the
# replay keeps the action the robot was sent), as the policy node drives. Everything else
# as there: 60k steps, batches of 256, the 10k-step critic warm-up, snapshots every 20k,
# judged with the shield on env1 and env2's validation seeds. Each seed as run:
#   bin/cae-explore train transfer --world worlds/train_dynamic.yaml \
#     --init models/pretrained_motion_checkpoint.pt --reward shaped --steps 60000 --seed S \
#     --max-minutes 45 --motion-cue --motion-lag 0.1 --people 4 --time-penalty 0.1 \
#     --timeout-penalty 50 --ttc-zone-speed relative --exploration-noise 0.1 --k-att 10 \
#     --batch-size 256 --snapshot-every 20000 --shield --out runs/shield_transfer/seedS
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
  shield: true
seeds: [0, 1, 2]
