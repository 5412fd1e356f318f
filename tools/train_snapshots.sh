#!/usr/bin/env bash
# Every transfer so far lost training success as it went on (goal rate of its first 150
# episodes ~0.6, of its last 0.0-0.4: models/runs/*/episodes.csv), so its last actor is not
# its best. This run keeps the actor every 20k steps and judges each snapshot on
# validation seeds (tools/eval_snapshots.py), disjoint from eval-avoid's test seeds.
# Recipe: the motion-cue pretrained model (models/pretrained_motion.md) transferred with the
# APF + TTC reward plus a time cost of PENALTY per step (default 0.1): the two single
# changes tried before failed apart (c_motion stood still, c_time had no way to see motion).
# WORLD=worlds/train_avoid.yaml trains on the avoidance-focused worlds instead.
# ZONES=relative sizes the TTC zones from each person's speed relative to the robot instead
# of the robot's own (rewards.py: a stopped robot otherwise sees no danger at all).
# SEED= (default 3) seeds the run: the same recipe again with another seed shows its spread.
# LAG= (default 0.1) how many seconds before the current scan the cue's scan is.
# NOISE= (default 0.2) the exploration noise on the actions, in tanh units.
# TTC_COSTS="D W" (default "3 1") the per-step costs of the TTC danger and warning zones.
# K_ATT= (default 2) the reward per metre of progress toward the goal: at 2, driving full
# speed toward the goal earns 0.1 a step and the speed term v/2 0.25 in any direction, so
# circling clear of people pays about as well as crossing their way (c_motion_rel_n1's env2
# time-outs: it wanders near the start at 0.4 m/s).
# BATCH= (default 40) transitions per TD3 update: every earlier run used 40 and swung between
# snapshots (c_katt10's env2 0.00-0.62 in validation); CleanRL and SB3 use 256.
# Resumable (run again to continue), one thread, a 60-minute budget (MINUTES= to change).
#   NAME=c_motion_time PENALTY=0.1 tools/train_snapshots.sh   -> OUT/NAME, OUT/NAME/snapshots.csv
#   NAME=c_motion_rel ZONES=relative tools/train_snapshots.sh
#   NAME=c_motion_rel_s4 ZONES=relative SEED=4 tools/train_snapshots.sh
#   NAME=c_motion_lag5 ZONES=relative LAG=0.5 tools/train_snapshots.sh
#   NAME=c_motion_rel_n1 ZONES=relative NOISE=0.1 tools/train_snapshots.sh
#   NAME=c_motion_rel_ttc01 ZONES=relative TTC_COSTS="0.3 0.1" MINUTES=25 tools/train_snapshots.sh
#   NAME=c_katt10 ZONES=relative NOISE=0.1 K_ATT=10 tools/train_snapshots.sh
#   NAME=c_katt10_b256 ZONES=relative NOISE=0.1 K_ATT=10 BATCH=256 tools/train_snapshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-runs/train}
penalty=${PENALTY:-0.1}
name=${NAME:-c_motion_time}
zones=${ZONES:-robot}
world=${WORLD:-worlds/train_dynamic.yaml}
minutes=${MINUTES:-60}
seed=${SEED:-3}
lag=${LAG:-0.1}
noise=${NOISE:-0.2}
ttc_costs=${TTC_COSTS:-3 1}
k_att=${K_ATT:-2}
batch=${BATCH:-40}
mkdir -p "$out"
bin/cae-explore train transfer --init models/pretrained_motion_checkpoint.pt \
  --world "$world" --reward transfer --out "$out/$name" --steps 240000 \
  --seed "$seed" --motion-cue --motion-lag "$lag" --time-penalty "$penalty" --ttc-zone-speed "$zones" \
  --exploration-noise "$noise" --ttc-costs $ttc_costs --k-att "$k_att" --batch-size "$batch" \
  --snapshot-every 20000 --max-minutes "$minutes" --no-progress >> "$out/$name.log" 2>&1
tools/env.sh python tools/eval_snapshots.py "$out/$name" --episodes 50 >> "$out/$name.log" 2>&1
