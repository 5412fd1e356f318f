"""CAE trials (shipped pretrained policy) with SocialForceParams(robot_sidestep=GAIN):
needs sidestep_experiment.patch applied (git apply), which was tried and not kept.
Run from the repository root: tools/env.sh python THIS_FILE GAIN WORLD FIRST_SEED END_SEED"""
import sys

sys.path.insert(0, "src")
import cae_explore.runner as runner
from cae_explore.sim.simulator import Simulator
from cae_explore.sim.pedestrians import SocialForceParams
gain = float(sys.argv[1]); world = sys.argv[2]; seeds = range(int(sys.argv[3]), int(sys.argv[4]))
runner.Simulator = lambda w: Simulator(w, social_force=SocialForceParams(robot_sidestep=gain))
from concurrent.futures import ProcessPoolExecutor
def one(seed):
    r, _, _ = runner.run_trial(f"worlds/{world}.yaml", seed=seed, policy="models/pretrained.npz")
    return seed, r
with ProcessPoolExecutor(2) as pool:
    rows = list(pool.map(one, seeds))
for seed, r in rows:
    print(f"{world} sidestep {gain} seed {seed}: {r.outcome} {r.time_s:.1f} s {r.distance_m:.1f} m {r.candidates} cand, min clearance {r.min_clearance_m:.2f}")
done = [r for _, r in rows if r.reached]
print(f"{world} sidestep {gain}: reached {len(done)}/{len(rows)}, time {sum(r.time_s for r in done)/max(len(done),1):.1f} s, distance {sum(r.distance_m for r in done)/max(len(done),1):.1f} m")
