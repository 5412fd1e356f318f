"""CAE trials (shipped pretrained policy) with SocialForceParams(robot_sidestep=GAIN).

Needs sidestep_experiment.patch applied (git apply), which was tried and not kept. The
runner has no way to pass social-force parameters, so this script swaps the simulator it
builds (an experiment's shortcut, not for the package).
Run from the repository root: tools/env.sh python THIS_FILE GAIN WORLD FIRST_SEED END_SEED
"""
import sys
from concurrent.futures import ProcessPoolExecutor

sys.path.insert(0, "src")
import cae_explore.runner as runner  # noqa: E402
from cae_explore.sim.pedestrians import SocialForceParams  # noqa: E402
from cae_explore.sim.simulator import Simulator  # noqa: E402

GAIN, WORLD = float(sys.argv[1]), sys.argv[2]
runner.Simulator = lambda w: Simulator(w, social_force=SocialForceParams(robot_sidestep=GAIN))


def one(seed):
    result, _, _ = runner.run_trial(f"worlds/{WORLD}.yaml", seed=seed,
                                    policy="models/pretrained.npz")
    return seed, result


def mean(values):
    return sum(values) / max(len(values), 1)


def main():
    with ProcessPoolExecutor(2) as pool:
        rows = list(pool.map(one, range(int(sys.argv[3]), int(sys.argv[4]))))
    for seed, r in rows:
        print(f"{WORLD} sidestep {GAIN} seed {seed}: {r.outcome} {r.time_s:.1f} s "
              f"{r.distance_m:.1f} m {r.candidates} cand, min clearance {r.min_clearance_m:.2f}")
    done = [r for _, r in rows if r.reached]
    print(f"{WORLD} sidestep {GAIN}: reached {len(done)}/{len(rows)}, time "
          f"{mean([r.time_s for r in done]):.1f} s, distance "
          f"{mean([r.distance_m for r in done]):.1f} m")


if __name__ == "__main__":
    main()
