"""The ``cae-explore`` command: ``python -m cae_explore COMMAND ...`` (or ``bin/cae-explore``).

Commands:
    train pretrain --world W --out DIR [--steps N] [--seed S]
    train transfer --init CHECKPOINT --world W --out DIR [--reward transfer|static] ...
    imitate --init CHECKPOINT --world W --out DIR [--iterations N] [--episodes N] ...
        (teacher-student transfer: the actor learns a privileged teacher's actions)
    run WORLD [--method cae|gdae|dijkstra] [--seed N] [--time-limit S] [--out DIR]
        [--controller policy|simple] [--model NPZ]
        (headless trial: one JSON line; with --out: the bag, the map, a picture, summary.json)
    analyze BAG... --out DIR      (results.csv, table.md and figures/WORLD.png from bags;
                                   bad bags are named, the others still analysed)
    report BAG --out DIR          (one run: map.pgm/.yaml, trajectory.png, summary.json)
    eval MODEL... --world W [--episodes N] [--out DIR]   (success / collision / timeout)
    eval-avoid MODEL... [--episodes N] --out DIR         (env1 and env2, table and bar chart)
    plot-training LABEL=RUN_DIR... --out PNG             (average-reward curves)
    bench WORLD... --methods cae gdae dijkstra --trials N --workers K --out DIR [--bags]
"""
import argparse
import sys
from dataclasses import asdict
from pathlib import Path

from . import jsonout
from .errors import CaeError
from .policy.rewards import TTC_ZONE_SPEEDS, RewardParams

# The actor the explorers drive with unless told: the one the launch files use.
DEFAULT_MODEL = Path(__file__).resolve().parents[2] / "models" / "pretrained.npz"


def main(argv=None):
    parser = argparse.ArgumentParser(prog="cae-explore", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    tr = sub.add_parser("train", help="train the TD3 policy")
    tr.add_argument("stage", choices=["pretrain", "transfer"])
    tr.add_argument("--world", required=True)
    tr.add_argument("--out", required=True)
    tr.add_argument("--steps", type=int, default=300_000)
    tr.add_argument("--seed", type=int, default=0)
    tr.add_argument("--init", help="checkpoint to start from (transfer)")
    tr.add_argument("--reward", choices=["static", "transfer"])
    tr.add_argument("--no-progress", action="store_true")
    tr.add_argument("--max-minutes", type=float, default=0.0,
                    help="stop (saved) at this much wall time, resumed parts included")
    tr.add_argument("--motion-cue", action="store_true",
                    help="the observation also holds the bins of an earlier scan")
    tr.add_argument("--motion-lag", type=float, default=0.1, metavar="S",
                    help="how much earlier that scan is, s (default 0.1)")
    tr.add_argument("--time-penalty", type=float, default=0.0,
                    help="cost per step added to the transfer reward (default 0)")
    tr.add_argument("--ttc-zone-speed", choices=TTC_ZONE_SPEEDS, default="robot",
                    help="size the TTC zones from the robot's speed (default) or each "
                         "other's speed relative to it")
    tr.add_argument("--ttc-costs", type=float, nargs=2, metavar=("DANGER", "WARNING"),
                    default=[RewardParams.c_danger, RewardParams.c_warning],
                    help="per-step costs of the TTC danger and warning zones "
                         f"(default {RewardParams.c_danger:g} and {RewardParams.c_warning:g})")
    tr.add_argument("--k-att", type=float, default=RewardParams.k_att, metavar="PER_M",
                    help="transfer reward per metre of progress toward the goal "
                         f"(default {RewardParams.k_att:g})")
    tr.add_argument("--exploration-noise", type=float, default=0.2, metavar="SIGMA",
                    help="std of the Gaussian noise on the actions in training, in tanh "
                         "units (default 0.2)")
    tr.add_argument("--batch-size", type=int, default=40, metavar="N",
                    help="transitions per TD3 update (default 40, DRL-robot-navigation's)")
    tr.add_argument("--snapshot-every", type=int, default=0, metavar="STEPS",
                    help="also keep the numpy actor every STEPS steps in OUT/snapshots/")
    im = sub.add_parser("imitate", help="teacher-student transfer (DAgger) of a TD3 actor")
    im.add_argument("--init", required=True, help="TD3 checkpoint whose actor is the student")
    im.add_argument("--world", required=True)
    im.add_argument("--out", required=True)
    im.add_argument("--seed", type=int, default=0)
    im.add_argument("--iterations", type=int, default=8)
    im.add_argument("--episodes", type=int, default=50, help="per iteration (default 50)")
    im.add_argument("--epochs", type=int, default=10,
                    help="passes over all labels after each iteration (default 10)")
    im.add_argument("--beta-decay", type=float, default=0.5,
                    help="the teacher drives with probability BETA_DECAY^i in iteration i")
    im.add_argument("--motion-cue", action="store_true",
                    help="the student's observation holds the bins of an earlier scan")
    im.add_argument("--motion-lag", type=float, default=0.1, metavar="S")
    im.add_argument("--teacher-horizon", type=float, default=3.0, metavar="S")
    im.add_argument("--teacher-margin", type=float, default=0.3, metavar="M")
    im.add_argument("--teacher-smoothness", type=float, default=0.0, metavar="M",
                    help="m of progress the teacher gives up per m/s or rad/s of change")
    im.add_argument("--teacher-keep-right", type=float, default=0.0, metavar="M",
                    help="m of progress a full right turn is worth to the teacher")
    im.add_argument("--quiet", action="store_true", help="no line per iteration")
    rn = sub.add_parser("run", help="one headless exploration trial")
    rn.add_argument("world")
    rn.add_argument("--method", choices=["cae", "gdae", "dijkstra"], default="cae")
    rn.add_argument("--seed", type=int, default=0)
    rn.add_argument("--time-limit", type=float, default=600.0)
    _add_controller_args(rn)
    rn.add_argument("--out", help="directory for the bag, map, picture and summary.json")
    an = sub.add_parser("analyze", help="results rows and tables from bags")
    an.add_argument("bags", nargs="+")
    an.add_argument("--out", required=True)
    rp = sub.add_parser("report", help="one bag's map files, trajectory picture and summary")
    rp.add_argument("bag")
    rp.add_argument("--out", required=True)
    ev = sub.add_parser("eval", help="seeded evaluation of actors in one world")
    ev.add_argument("models", nargs="+")
    ev.add_argument("--world", required=True)
    ev.add_argument("--episodes", type=int, default=200)
    ev.add_argument("--max-steps", type=int, default=300,
                    help="episode limit in 0.1 s steps (default 300 = 30 s)")
    ev.add_argument("--out")
    av = sub.add_parser("eval-avoid", help="the avoidance scenes env1 and env2 (paper Fig. 8)")
    av.add_argument("models", nargs="+")
    av.add_argument("--episodes", type=int, default=100)
    av.add_argument("--max-steps", type=int, default=300,
                    help="episode limit in 0.1 s steps (default 300 = 30 s)")
    av.add_argument("--out", required=True)
    for parser_ in (ev, av):
        parser_.add_argument("--safety", action="store_true",
                             help="pass the actions through the safety layer first, as the "
                                  "policy node does")
    pt = sub.add_parser("plot-training", help="average-reward curves from training logs")
    pt.add_argument("runs", nargs="+", help="LABEL=RUN_DIR")
    pt.add_argument("--out", required=True)
    pt.add_argument("--window", type=int, default=100)
    pt.add_argument("--transfer-check", nargs=2, metavar=("SCRATCH", "TRANSFER"),
                    help="labels of a from-scratch and a transferred run: print the steps "
                         "each needed to reach the scratch run's final average reward")
    bn = sub.add_parser("bench", help="every world x method x seed, in parallel")
    bn.add_argument("worlds", nargs="+")
    bn.add_argument("--methods", nargs="+", default=["cae", "gdae", "dijkstra"],
                    choices=["cae", "gdae", "dijkstra"])
    bn.add_argument("--trials", type=int, default=5)
    bn.add_argument("--workers", type=int, default=2)
    bn.add_argument("--time-limit", type=float, default=600.0)
    _add_controller_args(bn)
    bn.add_argument("--out", required=True)
    bn.add_argument("--bags", action="store_true",
                    help="also write each trial's bag to OUT/bags/ (for analyze)")
    args = parser.parse_args(argv)
    try:
        return _dispatch(args, parser)
    except CaeError as exc:  # a bad file or value: its message, not a traceback
        parser.exit(2, f"cae-explore {args.command}: error: {exc}\n")


def _dispatch(args, parser):
    """Run the parsed command; returns the exit status."""
    if args.command == "train":
        from .policy.td3 import TD3Config
        from .policy.train import TrainConfig, train
        if args.stage == "transfer" and not args.init:
            parser.error("train transfer needs --init CHECKPOINT")
        reward = args.reward or ("static" if args.stage == "pretrain" else "transfer")
        config = TrainConfig(world=args.world, out=args.out, reward=reward, steps=args.steps,
                             seed=args.seed, init=args.init, motion_cue=args.motion_cue,
                             motion_lag=args.motion_lag,
                             max_minutes=args.max_minutes, time_penalty=args.time_penalty,
                             snapshot_every=args.snapshot_every,
                             ttc_zone_speed=args.ttc_zone_speed,
                             c_danger=args.ttc_costs[0], c_warning=args.ttc_costs[1],
                             k_att=args.k_att,
                             td3=TD3Config(exploration_noise=args.exploration_noise,
                                           batch_size=args.batch_size))
        print(train(config, progress=not args.no_progress))
    elif args.command == "imitate":
        from .policy.imitation import ImitationConfig, imitate
        from .policy.teacher import TeacherParams
        config = ImitationConfig(world=args.world, out=args.out, init=args.init, seed=args.seed,
                                 iterations=args.iterations, episodes=args.episodes,
                                 epochs=args.epochs, beta_decay=args.beta_decay,
                                 motion_cue=args.motion_cue, motion_lag=args.motion_lag,
                                 teacher=TeacherParams(horizon=args.teacher_horizon,
                                                       margin=args.teacher_margin,
                                                       smoothness=args.teacher_smoothness,
                                                       keep_right=args.teacher_keep_right))
        print(imitate(config, progress=not args.quiet))
    elif args.command == "run":
        from .runner import run_trial
        out = Path(args.out) if args.out else None
        if out:
            out.mkdir(parents=True, exist_ok=True)
        result, explorer, sim = run_trial(args.world, method=args.method, seed=args.seed,
                                          time_limit=args.time_limit,
                                          bag=out / "run.bag" if out else None,
                                          policy=_policy(args, parser))
        if out:
            _save_run_files(out, result, explorer, sim)
        print(jsonout.dumps(asdict(result)))
    elif args.command == "analyze":
        from .analysis.bags import analyze_bags
        from .analysis.tables import world_tables, write_results
        rows, errors = analyze_bags(args.bags)
        for path, message in errors:
            print(f"skipped: {message}", file=sys.stderr)
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        if rows:
            from .analysis.report import world_figures
            from .analysis.tables import paper_targets
            write_results(rows, out / "results.csv")
            (out / "table.md").write_text(world_tables(rows))
            (out / "targets.md").write_text(paper_targets(rows))
            print(world_tables(rows))
            print(paper_targets(rows))
            for path in world_figures(args.bags, out / "figures"):
                print(f"figure: {path}")
        return 1 if errors and not rows else 0
    elif args.command == "report":
        from .analysis.bags import BagError
        from .analysis.report import result_line, write_run_report
        try:
            row = write_run_report(args.bag, args.out)
        except BagError as exc:
            print(f"cae-explore report: {exc}", file=sys.stderr)
            return 1
        print(result_line(row, args.out))
    elif args.command in ("eval", "eval-avoid"):
        from .policy.evaluate import bar_chart, evaluate, summaries_table
        repo = Path(__file__).resolve().parents[2]
        worlds = ([args.world] if args.command == "eval" else
                  [repo / "worlds" / "env1.yaml", repo / "worlds" / "env2.yaml"])
        out = Path(args.out) if args.out else None
        if out:
            out.mkdir(parents=True, exist_ok=True)
        summaries = []
        for world in worlds:
            for model in args.models:
                stem = Path(model).stem + ("_safety" if args.safety else "")
                csv_path = out / f"{stem}_{Path(world).stem}.csv" if out else None
                summaries.append(evaluate(model, world, args.episodes,
                                          max_steps=args.max_steps, per_episode_csv=csv_path,
                                          safety=args.safety))
                print(jsonout.dumps(asdict(summaries[-1])), flush=True)
        table = summaries_table(summaries)
        print(table)
        if out:
            (out / "table.md").write_text(table + "\n")
            bar_chart(summaries, out / "outcomes.png", f"{args.command}: {args.episodes} episodes")
    elif args.command == "bench":
        from .analysis.benchmark import run_benchmark
        run_benchmark(args.worlds, args.methods, args.trials, args.workers, args.out,
                      time_limit=args.time_limit, policy=_policy(args, parser),
                      bags=args.bags)
        print((Path(args.out) / "table.md").read_text())
    elif args.command == "plot-training":
        from .policy.curves import plot_curves
        runs = dict(r.split("=", 1) for r in args.runs)
        plot_curves(runs, args.out, window=args.window)
        print(args.out)
        if args.transfer_check:
            from .policy.curves import transfer_speedup
            scratch, transfer = args.transfer_check
            final, n_scratch, n_transfer = transfer_speedup(runs[scratch], runs[transfer],
                                                            args.window)
            verdict = ("pays" if n_transfer is not None and n_transfer <= n_scratch / 2
                       else "does NOT pay")
            print(jsonout.dumps({"scratch_final_average": round(final, 3),
                                 "scratch_steps": n_scratch, "transfer_steps": n_transfer,
                                 "transfer": verdict}))
    return 0


def _add_controller_args(sub):
    sub.add_argument("--controller", choices=["policy", "simple"], default="policy",
                     help="local controller: the TD3 policy (default) or the simple "
                          "go-to-point controller; Dijkstra always follows its path")
    sub.add_argument("--model", default=str(DEFAULT_MODEL),
                     help=f"numpy actor for --controller policy (default {DEFAULT_MODEL.name})")


def _policy(args, parser):
    """The model path for the runner, or None for the simple controller."""
    if args.controller == "simple":
        return None
    if not Path(args.model).is_file():
        parser.error(f"--model {args.model}: no such file")
    return args.model


def _save_run_files(out, result, explorer, sim):
    """The built map (PGM + YAML), a picture of the run, and summary.json."""
    import numpy as np
    from .sim.picture import draw_world
    explorer.grid.save(out / "map.yaml")
    canvas = draw_world(sim.world, scale=12)
    x0, y0, yaw0 = sim.world.start if sim.world.start else (0.0, 0.0, 0.0)
    c, s = np.cos(yaw0), np.sin(yaw0)

    def to_world(p):
        p = np.asarray(p, np.float64).reshape(-1, 2)
        return np.stack([x0 + c * p[:, 0] - s * p[:, 1], y0 + s * p[:, 0] + c * p[:, 1]], 1)
    canvas.polyline(to_world([t[1:] for t in explorer.trajectory]), "path", 2)
    if len(explorer.store):
        canvas.dots(to_world(explorer.store.xy), (0, 170, 0), 3)
    canvas.save(out / "trajectory.png")
    (out / "summary.json").write_text(jsonout.dumps(asdict(result), indent=2))


if __name__ == "__main__":
    sys.exit(main())
