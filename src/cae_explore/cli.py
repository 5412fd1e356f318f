"""The ``cae-explore`` command: ``python -m cae_explore COMMAND ...`` (or ``bin/cae-explore``).

Commands:
    train pretrain --world W --out DIR [--steps N] [--seed S] ...
    train transfer --init CHECKPOINT --world W --out DIR [--reward transfer|static] ...
    run WORLD [--method cae|gdae|frontier|dijkstra] [--seed N] [--time-limit S] [--out DIR]
        [--controller policy|simple] [--model NPZ]
        (headless trial: one JSON line; with --out: the bag, the map, a picture, summary.json)
    bench WORLD... --methods cae gdae frontier dijkstra --trials N --workers K --out DIR [--bags]
        [--address HOST:PORT]     (trials as Ray tasks, here or on a cluster; rerun to resume)
    sweep RECIPE --out DIR [--workers K] [--address HOST:PORT]
                                  (a grid of train options x seeds, each trained, then scored
                                   on validation seeds; rerun to resume)
    analyze BAG... --out DIR      (results.csv, table.md and figures/WORLD.png from bags;
                                   bad bags are named, the others still analysed)
    report BAG --out DIR          (one run: map.pgm/.yaml, trajectory.png, summary.json)
    eval MODEL... --world W [--episodes N] [--out DIR]   (success / collision / timeout)
    eval-avoid MODEL... [--episodes N] --out DIR         (env1 and env2, table and bar chart)
    plot-training LABEL=RUN_DIR... --out PNG             (average-reward curves)

Exit status: 0 done, 1 a bad input or a failed run (one line ``cae-explore CMD: error:
...`` on stderr), 2 a usage error (argparse's).
"""
import argparse
import inspect
import sys
from dataclasses import MISSING, asdict, fields
from pathlib import Path

from . import jsonout
from .errors import CaeError
from .policy.config import EVAL_MAX_STEPS
from .policy.rewards import REWARD_KINDS, TTC_ZONE_SPEEDS
from .resources import data_file

METHODS = ("cae", "gdae", "frontier", "dijkstra")


def main(argv=None):
    """Run one command; returns its exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.command_function(args)
    except CaeError as exc:  # a bad file or value: its message, not a traceback
        print(f"cae-explore {args.command}: error: {exc}", file=sys.stderr)
        return 1


def build_parser(parser_class=argparse.ArgumentParser):
    parser = parser_class(prog="cae-explore", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    _train_parser(sub)
    rn = _command(sub, "run", cmd_run, "one headless exploration trial")
    rn.add_argument("world")
    rn.add_argument("--method", choices=METHODS, default="cae")
    rn.add_argument("--seed", type=int, default=0)
    _trial_args(rn)
    rn.add_argument("--out", help="directory for the bag, map, picture and summary.json")
    bn = _command(sub, "bench", cmd_bench, "every world x method x seed, in parallel")
    bn.add_argument("worlds", nargs="+")
    bn.add_argument("--methods", nargs="+", default=list(METHODS), choices=METHODS)
    bn.add_argument("--trials", type=int, default=5)
    bn.add_argument("--workers", type=int, default=2,
                    help="trials at once (default 2; on this computer, Ray's CPUs)")
    bn.add_argument("--address", metavar="HOST:PORT",
                    help="run the trials on this Ray cluster (default: Ray on this computer)")
    _trial_args(bn)
    bn.add_argument("--out", required=True)
    bn.add_argument("--bags", action="store_true",
                    help="also write each trial's bag to OUT/bags/ (for analyze)")
    sw = _command(sub, "sweep", cmd_sweep,
                  "a recipe's grid of train options x seeds, trained and scored on Ray")
    sw.add_argument("recipe", help="a recipe YAML file (recipes/)")
    sw.add_argument("--out", required=True)
    sw.add_argument("--workers", type=int, default=2,
                    help="jobs at once (default 2; on this computer, Ray's CPUs)")
    sw.add_argument("--address", metavar="HOST:PORT",
                    help="run the jobs on this Ray cluster (default: Ray on this computer)")
    an = _command(sub, "analyze", cmd_analyze, "results rows and tables from bags")
    an.add_argument("bags", nargs="+")
    an.add_argument("--out", required=True)
    rp = _command(sub, "report", cmd_report,
                  "one bag's map files, trajectory picture and summary")
    rp.add_argument("bag")
    rp.add_argument("--out", required=True)
    ev = _command(sub, "eval", cmd_eval, "seeded evaluation of actors in one world")
    ev.add_argument("models", nargs="+")
    ev.add_argument("--world", required=True)
    ev.add_argument("--episodes", type=int, default=200)
    ev.add_argument("--out")
    av = _command(sub, "eval-avoid", cmd_eval,
                  "the avoidance scenes env1 and env2 (paper Fig. 8)")
    av.add_argument("models", nargs="+")
    av.add_argument("--episodes", type=int, default=100)
    av.add_argument("--out", required=True)
    max_steps = EVAL_MAX_STEPS
    for parser_ in (ev, av):
        parser_.add_argument("--max-steps", type=int, default=max_steps,
                             help=f"episode limit in 0.1 s steps (default {max_steps})")
        parser_.add_argument("--safety", action="store_true",
                             help="pass the actions through the safety layer first, as the "
                                  "policy node does")
        parser_.add_argument("--shield", choices=("on", "off"), default="off",
                             help="on: track people from the laser and pass the actions "
                                  "through the time-to-collision shield, then the safety "
                                  "layer, as the policy node does (default off)")
    pt = _command(sub, "plot-training", cmd_plot_training,
                  "average-reward curves from training logs")
    pt.add_argument("runs", nargs="+", help="LABEL=RUN_DIR")
    pt.add_argument("--out", required=True)
    pt.add_argument("--window", type=int, default=100)
    pt.add_argument("--transfer-check", nargs=2, metavar=("SCRATCH", "TRANSFER"),
                    help="labels of a from-scratch and a transferred run: print the steps "
                         "each needed to reach the scratch run's final average reward")
    return parser


def _command(sub, name, function, help):
    parser = sub.add_parser(name, help=help, description=help)
    parser.set_defaults(command_function=function)
    return parser


# ---------------------------------------------------------------- options from dataclasses

def _default_of(owner, name):
    """The default of dataclass field or function argument ``name`` of ``owner``."""
    if isinstance(owner, type) and hasattr(owner, "__dataclass_fields__"):
        field_ = {f.name: f for f in fields(owner)}[name]
        return field_.default if field_.default is not MISSING else field_.default_factory()
    return inspect.signature(owner).parameters[name].default


def _field_option(parser, owner, name, help, flag=None, **kwargs):
    """An option whose default and type are those of ``owner``'s field ``name``."""
    default = _default_of(owner, name)
    flag = flag or "--" + name.replace("_", "-")
    if isinstance(default, bool):
        parser.add_argument(flag, dest=name, action="store_true", help=help)
    else:
        parser.add_argument(flag, dest=name, type=type(default), default=default,
                            help=f"{help} (default {default:g})" if isinstance(
                                default, (int, float)) else f"{help} (default {default})",
                            **kwargs)


def _train_parser(sub):
    from .policy.config import TD3Config, TrainConfig
    tr = _command(sub, "train", cmd_train, "train the TD3 policy")
    tr.add_argument("stage", choices=["pretrain", "transfer"])
    tr.add_argument("--world", required=True)
    tr.add_argument("--out", required=True)
    tr.add_argument("--init", help="checkpoint to start from (transfer)")
    tr.add_argument("--reward", choices=list(REWARD_KINDS),
                    help="default: static for pretrain, transfer for transfer")
    tr.add_argument("--no-progress", action="store_true")
    _field_option(tr, TrainConfig, "steps", "environment steps of 0.1 s")
    _field_option(tr, TrainConfig, "seed", "random seed")
    _field_option(tr, TrainConfig, "max_minutes",
                  "stop (saved) at this much wall time, resumed parts included; 0: none")
    _field_option(tr, TrainConfig, "motion_cue",
                  "the observation also holds the bins of an earlier scan")
    _field_option(tr, TrainConfig, "motion_lag", "how much earlier that scan is, s",
                  metavar="S")
    _field_option(tr, TrainConfig, "people",
                  "the observation also holds the laser tracker's N nearest people",
                  metavar="N")
    _field_option(tr, TrainConfig, "time_penalty", "cost per step added to the transfer reward")
    tr.add_argument("--ttc-zone-speed", choices=TTC_ZONE_SPEEDS,
                    default=_default_of(TrainConfig, "ttc_zone_speed"),
                    help="size the TTC zones from the robot's speed or each other's speed "
                         "relative to it")
    danger, warning = _default_of(TrainConfig, "c_danger"), _default_of(TrainConfig, "c_warning")
    tr.add_argument("--ttc-costs", type=float, nargs=2, metavar=("DANGER", "WARNING"),
                    default=[danger, warning],
                    help="per-step costs of the TTC danger and warning zones "
                         f"(default {danger:g} and {warning:g})")
    _field_option(tr, TrainConfig, "timeout_penalty",
                  "cost of the step an episode times out (shaped reward only)")
    _field_option(tr, TrainConfig, "k_att",
                  "transfer reward per metre of progress toward the goal", metavar="PER_M")
    _field_option(tr, TD3Config, "exploration_noise",
                  "std of the Gaussian noise on the actions in training, tanh units",
                  metavar="SIGMA")
    _field_option(tr, TD3Config, "batch_size", "transitions per TD3 update", metavar="N")
    _field_option(tr, TD3Config, "hidden1", "units of the first hidden layer (actor, critics)",
                  metavar="N")
    _field_option(tr, TD3Config, "hidden2", "units of the second hidden layer", metavar="N")
    _field_option(tr, TrainConfig, "demo_episodes",
                  "episodes of the constant-velocity planner (it sees the simulator's people) "
                  "kept as demonstrations", metavar="N")
    _field_option(tr, TrainConfig, "demo_fraction",
                  "share of each batch from the demonstrations at the start", metavar="F")
    _field_option(tr, TrainConfig, "demo_steps",
                  "steps over which that share falls to 0", metavar="STEPS")
    _field_option(tr, TrainConfig, "shield",
                  "pass every action through the people tracker, the time-to-collision "
                  "shield and the safety layer, as the policy node drives; the replay keeps "
                  "the action sent")
    _field_option(tr, TrainConfig, "snapshot_every",
                  "also keep the numpy actor every STEPS steps in OUT/snapshots/; 0: none",
                  metavar="STEPS")


def _trial_args(sub):
    from .runner import run_trial
    time_limit = _default_of(run_trial, "time_limit")
    sub.add_argument("--time-limit", type=float, default=time_limit,
                     help=f"simulated s before the outcome timeout (default {time_limit:g})")
    sub.add_argument("--controller", choices=["policy", "simple"], default="policy",
                     help="local controller: the TD3 policy (default) or the simple "
                          "go-to-point controller; Dijkstra always follows its path")
    sub.add_argument("--model", help="numpy actor for --controller policy (default: the "
                                     "shipped models/pretrained.npz)")
    sub.add_argument("--shield", choices=("on", "off"), default="on",
                     help="the people tracker and time-to-collision shield before the safety "
                          "layer, as the nodes run by default (default on)")


# ---------------------------------------------------------------- the commands

class _RaisingParser(argparse.ArgumentParser):
    """A parser whose errors are CaeErrors, for options that come from a file."""

    def error(self, message):
        raise CaeError(message)


def train_config(stage, options, out):
    """The :class:`TrainConfig` that ``cae-explore train STAGE --out OUT`` with
    ``options`` (a mapping of its option names, dashes or underscores, to values; True
    for a flag, a list for an option of several values) would train; a CaeError naming a
    bad option."""
    argv = ["train", str(stage), "--out", str(out)]
    for name, value in options.items():
        flag = "--" + str(name).replace("_", "-")
        if value is True:
            argv.append(flag)
        elif value is not False and value is not None:
            argv += [flag, *map(str, value if isinstance(value, (list, tuple)) else [value])]
    args = build_parser(_RaisingParser).parse_args(argv)
    return _train_config(args)


def cmd_train(args):
    from .policy.train import train
    print(train(_train_config(args), progress=not args.no_progress))
    return 0


def _train_config(args):
    from .policy.config import TD3Config, TrainConfig
    if args.stage == "transfer" and not args.init:
        raise CaeError("train transfer needs --init CHECKPOINT")
    reward = args.reward or ("static" if args.stage == "pretrain" else "transfer")
    return TrainConfig(world=args.world, out=args.out, reward=reward, steps=args.steps,
                         seed=args.seed, init=args.init, motion_cue=args.motion_cue,
                         motion_lag=args.motion_lag, people=args.people,
                         max_minutes=args.max_minutes,
                         time_penalty=args.time_penalty, snapshot_every=args.snapshot_every,
                         ttc_zone_speed=args.ttc_zone_speed, c_danger=args.ttc_costs[0],
                         c_warning=args.ttc_costs[1], k_att=args.k_att,
                         timeout_penalty=args.timeout_penalty,
                         demo_episodes=args.demo_episodes, demo_fraction=args.demo_fraction,
                         demo_steps=args.demo_steps, shield=args.shield,
                         td3=TD3Config(exploration_noise=args.exploration_noise,
                                       batch_size=args.batch_size, hidden1=args.hidden1,
                                       hidden2=args.hidden2))


def cmd_sweep(args):
    from .sweep import run_sweep
    _output_dir(args.out)
    run_sweep(args.recipe, args.out, workers=args.workers, address=args.address)
    print((Path(args.out) / "table.md").read_text())
    return 0


def cmd_run(args):
    from .runner import run_trial
    out = None
    if args.out:
        _needs_rosbags("run --out")
        out = _output_dir(args.out)
        if (out / "run.bag").exists():  # never overwrite a recorded run
            raise CaeError(f"--out {out}: holds a run already (run.bag): give another --out "
                           "or remove it")
    result, explorer, sim = run_trial(args.world, method=args.method, seed=args.seed,
                                      time_limit=args.time_limit,
                                      bag=out / "run.bag" if out else None,
                                      policy=_policy(args), shield=args.shield == "on")
    if out:
        _save_run_files(out, result, explorer, sim)
    print(jsonout.dumps(asdict(result)))
    return 0


def cmd_bench(args):
    from .analysis.benchmark import run_benchmark
    _output_dir(args.out)
    run_benchmark(args.worlds, args.methods, args.trials, args.workers, args.out,
                  time_limit=args.time_limit, policy=_policy(args), bags=args.bags,
                  shield=args.shield == "on", address=args.address)
    print((Path(args.out) / "table.md").read_text())
    return 0


def _needs_module(module, command, why):
    """A CaeError naming ``module`` when this Python lacks it (the robot runtime has only
    numpy, scipy and pyyaml; the development environment, .venv, has the rest)."""
    import importlib
    try:
        importlib.import_module(module)
    except ImportError:
        raise CaeError(f"{command}: {why}, and {module} is not installed here (the "
                       "development environment, .venv, has it)") from None


def _needs_rosbags(command):
    """Bags are read and written with rosbags (Python >= 3.10, the development venv)."""
    _needs_module("rosbags", command, f"{command.split()[0]} reads bags with rosbags")


def cmd_analyze(args):
    _needs_rosbags("analyze")
    from .analysis.bags import analyze_bags
    from .analysis.report import world_figures
    from .analysis.tables import paper_targets, world_tables, write_results
    rows, errors = analyze_bags(args.bags)
    for _path, message in errors:
        print(f"cae-explore analyze: skipped: {message}", file=sys.stderr)
    if not rows:
        raise CaeError("no bag could be analysed")
    out = _output_dir(args.out)
    write_results(rows, out / "results.csv")
    (out / "table.md").write_text(world_tables(rows))
    (out / "targets.md").write_text(paper_targets(rows))
    print(world_tables(rows))
    print(paper_targets(rows))
    for path in world_figures(args.bags, out / "figures"):
        print(f"figure: {path}")
    return 0


def cmd_report(args):
    _needs_rosbags("report")
    _output_dir(args.out)
    from .analysis.report import result_line, write_run_report
    row = write_run_report(args.bag, args.out)  # BagError is a CaeError
    print(result_line(row, args.out))
    return 0


def cmd_eval(args):
    out = _output_dir(args.out) if args.out else None
    _needs_module("gymnasium", args.command, "its episodes run in the gymnasium environment")
    from .policy.evaluate import bar_chart, evaluate, summaries_table
    worlds = ([args.world] if args.command == "eval" else
              [data_file("worlds", "env1.yaml"), data_file("worlds", "env2.yaml")])
    summaries = []
    labels = model_labels(args.models)
    for world in worlds:
        for model, label in zip(args.models, labels):
            shield = args.shield == "on"
            stem = label + ("_shield" if shield else "_safety" if args.safety else "")
            csv_path = out / f"{stem}_{Path(world).stem}.csv" if out else None
            summary = evaluate(model, world, args.episodes, max_steps=args.max_steps,
                               per_episode_csv=csv_path, safety=args.safety, shield=shield)
            if label != Path(model).stem:  # the table tells the models apart too
                summary.model = summary.model.replace(Path(model).name, label, 1)
            summaries.append(summary)
            print(jsonout.dumps(asdict(summaries[-1])), flush=True)
    table = summaries_table(summaries)
    print(table)
    if out:
        (out / "table.md").write_text(table + "\n")
        bar_chart(summaries, out / "outcomes.png", f"{args.command}: {args.episodes} episodes")
    return 0


def model_labels(models):
    """A label per model path, unique among them: the file's stem, or where two share it
    (snapshots of several runs are all ``actor_STEPS.npz``), as many of the directories
    above it as tell them apart, joined by ``_`` (their per-episode files and table rows
    would otherwise be one)."""
    parts = [Path(m).with_suffix("").parts for m in models]
    for depth in range(1, max(len(p) for p in parts) + 1):
        labels = ["_".join(p[-depth:]) for p in parts]
        if len(set(labels)) == len(labels):
            return labels
    raise CaeError("the same model is given twice: " + ", ".join(
        sorted({m for m in models if list(map(str, models)).count(str(m)) > 1})))


def cmd_plot_training(args):
    from .policy.curves import plot_curves, transfer_speedup
    runs = {}
    for item in args.runs:
        label, sep, run_dir = item.partition("=")
        if not sep or not label or not run_dir:
            raise CaeError(f"{item!r}: expected LABEL=RUN_DIR")
        runs[label] = run_dir
    plot_curves(runs, args.out, window=args.window)
    print(args.out)
    if args.transfer_check:
        scratch, transfer = args.transfer_check
        for label in (scratch, transfer):
            if label not in runs:
                raise CaeError(f"--transfer-check {label}: not one of the labels {sorted(runs)}")
        final, n_scratch, n_transfer = transfer_speedup(runs[scratch], runs[transfer],
                                                        args.window)
        verdict = ("pays" if n_transfer is not None and n_transfer <= n_scratch / 2
                   else "does NOT pay")
        print(jsonout.dumps({"scratch_final_average": round(final, 3),
                             "scratch_steps": n_scratch, "transfer_steps": n_transfer,
                             "transfer": verdict}))
    return 0


# ---------------------------------------------------------------- helpers

def _output_dir(path):
    """``--out``: the directory, made if missing; a CaeError if it cannot be made or written."""
    import os
    out = Path(path)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:  # a file in the way, no permission, a read-only file system
        raise CaeError(f"--out {out}: cannot make the directory ({exc.strerror or exc})") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise CaeError(f"--out {out}: the directory is not writable")
    return out


def _policy(args):
    """The model path for the runner, or None for the simple controller."""
    if args.controller == "simple":
        return None
    model = Path(args.model) if args.model else data_file("models", "pretrained.npz")
    if not model.is_file():
        raise CaeError(f"--model {model}: no such file")
    return str(model)


def _save_run_files(out, result, explorer, sim):
    """The built map (PGM + YAML), a picture of the run, and summary.json."""
    import numpy as np

    from .frames import to_parent
    from .sim.picture import draw_world, picture_scale
    explorer.grid.save(out / "map.yaml")
    canvas = draw_world(sim.world, scale=picture_scale(sim.world.bounds))
    start = sim.world.start if sim.world.start else (0.0, 0.0, 0.0)
    path = np.asarray([t[1:] for t in explorer.trajectory], np.float64).reshape(-1, 2)
    canvas.polyline(to_parent(start, path), "path", 2)
    if len(explorer.store):
        canvas.dots(to_parent(start, explorer.store.xy), (0, 170, 0), 3)
    canvas.save(out / "trajectory.png")
    (out / "summary.json").write_text(jsonout.dumps(asdict(result), indent=2))


if __name__ == "__main__":
    sys.exit(main())
