# The people-seeing shaped transfer of ../people_shaped/recipe.yaml, with the constant-
# velocity planner's demonstrations (it sees the simulator's people; training only): 200
# episodes of it in a buffer of their own, half of each batch from it at the start,
# falling to none over 40k steps. Everything else as there: 60k steps, batches of 256,
# the 10k-step critic warm-up, snapshots every 20k scored on env1 and env2's validation
# seeds. Each seed as run: runs/demo_transfer/run.sh S, i.e.
#   bin/cae-explore train transfer --world worlds/train_dynamic.yaml \
#     --init models/pretrained_motion_checkpoint.pt --reward shaped --steps 60000 --seed S \
#     --max-minutes 45 --motion-cue --motion-lag 0.1 --people 4 --time-penalty 0.1 \
#     --timeout-penalty 50 --ttc-zone-speed relative --exploration-noise 0.1 --k-att 10 \
#     --batch-size 256 --snapshot-every 20000 \
#     --demo-episodes 200 --demo-fraction 0.5 --demo-steps 40000 --out runs/demo_transfer/seedS
# or as a sweep: bin/cae-explore sweep experiments/demo_transfer/recipe.yaml --out runs/sweeps/demo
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
  demo_episodes: 200
  demo_fraction: 0.5
  demo_steps: 40000
seeds: [0, 1, 2]
evaluate:
  episodes: 50
  snapshots: true
