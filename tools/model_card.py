#!/usr/bin/env python3
"""Write a model card (Markdown) for a trained actor from its run directory and evaluations.

  tools/model_card.py RUN_DIR MODEL_NAME --command "..." --eval EVAL_JSON... > models/NAME.md

RUN_DIR holds config.json and episodes.csv written by the trainer; each EVAL_JSON line is
what `cae-explore eval` prints for one (model, world).
"""
import argparse
import csv
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))
from cae_explore.policy.observation import ObservationParams, observation_layout  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("name")
    parser.add_argument("--command", required=True, help="the training command, verbatim")
    parser.add_argument("--eval", nargs="*", default=[], help="files of eval JSON lines")
    parser.add_argument("--note", default="")
    args = parser.parse_args()
    run = Path(args.run_dir)
    config = json.loads((run / "config.json").read_text())
    with open(run / "episodes.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    last = rows[-1]
    obs = ObservationParams(motion_cue=config.get("motion_cue", False),  # older runs: none
                            motion_lag=config.get("motion_lag", 0.1))
    print(f"# Model card: {args.name}\n")
    print(f"Numpy actor (`{args.name}.npz`): {config['td3']['hidden1']}-{config['td3']['hidden2']}"
          " ReLU layers, tanh head; trained with TD3 (`cae_explore.policy.td3`).\n")
    print("## Interface")
    print(f"- Observation ({obs.size} float32): {observation_layout(obs)}; range_cap "
          f"{obs.range_cap} m, goal_cap {obs.goal_cap} m, frontal {obs.fov_deg:g} deg.")
    print(f"- Action: tanh outputs a0, a1 in [-1, 1]: v = (a0 + 1) / 2 x {obs.v_max} m/s, "
          f"w = a1 x {obs.w_max} rad/s.\n")
    print("## Training")
    print(f"- Command: `{args.command}`")
    print(f"- World: `{Path(config['world']).name}`, reward `{config['reward']}`, seed "
          f"{config['seed']}, init `{config['init']}`.")
    print(f"- Steps: {last['steps']} environment steps of 0.1 s in {last['episode']} episodes; "
          f"wall time {float(last['wall_s']) / 60:.1f} min on one core (the machine: "
          "machine.md beside the card).")
    print(f"- Curriculum: goals within {config['curriculum_start']} -> {config['curriculum_end']} m "
          f"over {config['curriculum_steps']} steps. TD3: {json.dumps(config['td3'])}.")
    reward_keys = ("time_penalty", "ttc_zone_speed", "c_danger", "c_warning", "k_att")
    settings = {k: config[k] for k in reward_keys if k in config}  # older runs: fewer
    if config["reward"] == "transfer" and settings:
        print("- Transfer reward settings (`cae_explore.policy.rewards.RewardParams`, the rest "
              f"at their defaults): {json.dumps(settings)}.")
    tail = rows[-200:]
    events = [r["event"] for r in tail]
    print(f"- Last {len(tail)} training episodes: goal {events.count('goal')}, collision "
          f"{events.count('collision')}, timeout {events.count('timeout')}.\n")
    print("## Results (seeded evaluations, numpy actor)")
    print("| world | episodes | success | collision | timeout | min distance to a person (m) |")
    print("|---|---|---|---|---|---|")
    for path in args.eval:
        for line in Path(path).read_text().splitlines():
            if line.startswith("{"):
                e = json.loads(line)
                print(f"| {e['world']} | {e['episodes']} | {e['success']:.3f} | "
                      f"{e['collision']:.3f} | {e['timeout']:.3f} | "
                      f"{e['min_pedestrian_distance_m']:.3f} |")
    if args.note:
        print(f"\n{args.note}")


if __name__ == "__main__":
    main()
