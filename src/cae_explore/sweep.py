"""Training sweeps: a recipe's grid of ``train`` options x seeds, each job a Ray task
(:mod:`cae_explore.jobs`) that trains within its wall-time budget and then scores its
model on validation seeds.

A recipe is a YAML file (``recipes/*.yaml``)::

    stage: transfer                # pretrain | transfer
    train:                         # `cae-explore train` options, as on its command line
      world: worlds/train_dynamic.yaml
      init: models/pretrained_checkpoint.pt
      steps: 80000
      max_minutes: 60              # each job's wall-time budget
    grid:                          # a list of values per option: a job per combination
      k_att: [2, 10]
    seeds: [0, 1, 2]
    evaluate:                      # all optional
      episodes: 50                 # per scene (default 50)
      world: worlds/train_dynamic.yaml   # eval's world (default: the training world)
      max_steps: 300               # per episode, 0.1 s steps
      shield: false                # eval-avoid through the tracker and shield
      snapshots: false             # score every snapshot (train's snapshot_every) too, and
                                   # report the best on env1 and env2, not the last actor

Paths are relative to the directory the sweep runs in. Each job trains into
``OUT/runs/POINT_seedS`` (resumed there if it was cut off), then runs ``eval`` on the
evaluation world and ``eval-avoid``'s env1 and env2, all from ``VALIDATION_SEED`` (disjoint
from the test seeds), and appends its row to ``OUT/results.csv``. ``OUT/table.md`` gives
each seed, the mean and the spread (sample standard deviation) of every grid point. A
rerun into the same ``OUT`` does only the jobs missing there.
"""
import itertools
import statistics
import time
from pathlib import Path

import yaml

from .errors import CaeError, ParameterError
from .jobs import run_jobs, write_rows
from .params import check_int

FIELDS = ["point", "seed", "steps", "wall_min", "world", "world_success", "env1_success",
          "env1_collision", "env2_success", "env2_collision", "model"]
SCORES = ["world_success", "env1_success", "env1_collision", "env2_success", "env2_collision"]
RECIPE_KEYS = {"stage", "train", "grid", "seeds", "evaluate"}
EVALUATE_KEYS = {"episodes", "world", "max_steps", "shield", "snapshots"}
SCENES = ("env1", "env2")


def load_recipe(path):
    """The recipe at ``path`` as a dict, checked; a :class:`ParameterError` names the
    key at fault."""
    try:
        recipe = yaml.safe_load(Path(path).read_text())
    except OSError as exc:
        raise ParameterError(f"{path}: cannot read the recipe ({exc.strerror or exc})") from None
    except yaml.YAMLError as exc:
        raise ParameterError(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(recipe, dict):
        raise ParameterError(f"{path}: a recipe is a mapping of {sorted(RECIPE_KEYS)}")
    unknown = set(recipe) - RECIPE_KEYS
    if unknown:
        raise ParameterError(f"{path}: unknown keys {sorted(unknown)} (a recipe has "
                             f"{sorted(RECIPE_KEYS)})")
    train, grid = recipe.get("train") or {}, recipe.get("grid") or {}
    for name, value in (("train", train), ("grid", grid), ("evaluate", recipe.get("evaluate"))):
        if value is not None and not isinstance(value, dict):
            raise ParameterError(f"{path}: {name} must be a mapping of options")
    for name in ("out", "no_progress", "no-progress"):
        if name in train or name in grid:
            raise ParameterError(f"{path}: {name} is the sweep's to set, not the recipe's")
    if "seed" in train or "seed" in grid:
        raise ParameterError(f"{path}: give the seeds as seeds: [..], not as a train option")
    both = set(train) & set(grid)
    if both:
        raise ParameterError(f"{path}: {sorted(both)} both in train and in grid")
    for name, values in grid.items():
        if not isinstance(values, list) or not values:
            raise ParameterError(f"{path}: grid.{name} must be a non-empty list of values")
    seeds = recipe.get("seeds")
    if not isinstance(seeds, list) or not seeds or len(set(map(str, seeds))) < len(seeds):
        raise ParameterError(f"{path}: seeds must be a list of different integers")
    for seed in seeds:
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise ParameterError(f"{path}: seed {seed!r} is not an integer")
        check_int("sweep.seed", seed, 0, 2 ** 31)
    evaluate = dict(recipe.get("evaluate") or {})
    unknown = set(evaluate) - EVALUATE_KEYS
    if unknown:
        raise ParameterError(f"{path}: evaluate: unknown keys {sorted(unknown)} (it has "
                             f"{sorted(EVALUATE_KEYS)})")
    evaluate.setdefault("episodes", 50)
    evaluate.setdefault("max_steps", 300)
    evaluate.setdefault("shield", False)
    evaluate.setdefault("snapshots", False)
    check_int("sweep.evaluate.episodes", evaluate["episodes"], 1, 10 ** 5)
    check_int("sweep.evaluate.max_steps", evaluate["max_steps"], 1, 10 ** 6)
    for name in ("shield", "snapshots"):
        if not isinstance(evaluate[name], bool):
            raise ParameterError(f"{path}: evaluate.{name} must be true or false")
    recipe = {"stage": recipe.get("stage"), "train": train, "grid": grid, "seeds": seeds,
              "evaluate": evaluate}
    for point in points(recipe):  # every point's options, checked as train checks them
        _config(recipe, point, seeds[0], Path("unchecked"), path)  # (seeds: checked above)
    return recipe


def points(recipe):
    """The grid's combinations, each a dict of option -> value (one empty one without a
    grid)."""
    names = sorted(recipe["grid"])
    return [dict(zip(names, values))
            for values in itertools.product(*(recipe["grid"][n] for n in names))]


def point_label(point):
    """``k_att=10,batch_size=256``: a grid point as text (``-`` for no grid)."""
    return ",".join(f"{k}={_text(v)}" for k, v in point.items()) or "-"


def _text(value):
    return " ".join(map(str, value)) if isinstance(value, list) else str(value)


def _config(recipe, point, seed, out, where="recipe"):
    from .cli import train_config
    options = {**recipe["train"], **point, "seed": seed}
    try:
        return train_config(recipe["stage"], options, out)
    except CaeError as exc:
        raise ParameterError(f"{where}: {point_label(point)}, seed {seed}: {exc}") from None


def _absolute(options):
    """Options that name files (``world``, ``init``), made absolute: workers run in
    directories of their own."""
    return {k: str(Path(v).resolve()) if k in ("world", "init") and isinstance(v, str) else v
            for k, v in options.items()}


def _job(job):
    """One training run and its validation scores: ``(row, files)``."""
    from .policy.evaluate import VALIDATION_SEED, evaluate
    from .policy.train import train
    recipe, point, seed = job["recipe"], job["point"], job["seed"]
    run = Path(job["run"])
    t0 = time.monotonic()
    actor = train(_config(recipe, point, seed, run), progress=False)
    wall_min = (time.monotonic() - t0) / 60.0
    ev = recipe["evaluate"]
    world = ev.get("world") or recipe["train"].get("world") or point.get("world")
    scenes = {"world": world, **job["scenes"]}

    def score(model):
        return {name: evaluate(model, path, ev["episodes"], seed=VALIDATION_SEED,
                               max_steps=ev["max_steps"], shield=ev["shield"])
                for name, path in scenes.items()}
    last = str(actor)
    candidates = [last]
    if ev["snapshots"]:
        candidates += sorted(str(p) for p in (run / "snapshots").glob("actor_*.npz"))
    scored = [(score(model), model) for model in candidates]
    # the best on the people scenes, then on the world; the last actor on a tie
    scores, actor = max(scored, key=lambda s: (sum(s[0][n].success for n in SCENES),
                                               s[0]["world"].success, s[1] == last))
    steps = _steps_trained(actor)
    row = {"point": job["point_label"], "seed": seed, "steps": steps,
           "wall_min": round(wall_min, 2), "world": scores["world"].world,
           "world_success": scores["world"].success,
           "model": str(Path(actor).relative_to(job["out"]))}
    for scene in SCENES:
        row[f"{scene}_success"] = scores[scene].success
        row[f"{scene}_collision"] = scores[scene].collision
    keep = [run / "episodes.csv", run / "actor.npz", Path(actor)]
    files = {str(p.relative_to(job["out"])): p.read_bytes() for p in keep if p.exists()}
    return row, files


def _steps_trained(actor):
    """Environment steps the actor was trained for (the trainer writes them in its meta)."""
    from .policy.actor import NumpyActor
    return int(NumpyActor.load(actor).meta.get("steps", 0))


def _key(item):
    """A job's identity, from a job (its ``point_label``) or a row (its ``point``)."""
    label = item["point_label"] if "point_label" in item else item["point"]
    return (str(label), str(item["seed"]))


def run_sweep(recipe_path, out, workers=1, address=None, progress=True):
    """Run the recipe's jobs not yet in ``out/results.csv``; write ``out/table.md``;
    returns all rows."""
    recipe = load_recipe(recipe_path)
    evaluate = dict(recipe["evaluate"])
    if evaluate.get("world"):
        evaluate["world"] = str(Path(evaluate["world"]).resolve())
    recipe = {**recipe, "train": _absolute(recipe["train"]), "evaluate": evaluate}
    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    from .resources import data_file
    scenes = {scene: str(data_file("worlds", f"{scene}.yaml")) for scene in SCENES}
    jobs = []
    for point in points(recipe):
        name = "_".join(f"{k}{_text(v)}".replace(" ", "-").replace("/", "-")
                        for k, v in point.items()) or "run"
        for seed in recipe["seeds"]:
            jobs.append({"recipe": recipe, "point": _absolute(point), "seed": seed,
                         "point_label": point_label(point), "scenes": scenes,
                         "out": str(out), "run": str(out / "runs" / f"{name}_seed{seed}")})
    # (settings: what every row depends on; more seeds or grid values may join later)
    rows = run_jobs(_job, jobs, _key, out / "results.csv", FIELDS, workers=workers,
                    address=address, progress=progress, command="sweep",
                    settings={k: recipe[k] for k in ("stage", "train", "evaluate")})
    order = {point_label(p): k for k, p in enumerate(points(recipe))}
    rows.sort(key=lambda r: (order.get(r["point"], len(order)), r["point"], int(r["seed"])))
    write_rows(out / "results.csv", FIELDS, rows)
    (out / "table.md").write_text(sweep_table(rows))
    return rows


def sweep_table(rows):
    """Markdown: per grid point a row per seed, then its mean and spread."""
    head = ["point", "seed", "steps", "wall (min)", "world", *SCORES]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for point in dict.fromkeys(r["point"] for r in rows):
        group = [r for r in rows if r["point"] == point]
        for r in group:
            lines.append(f"| {point} | {r['seed']} | {r['steps']} | {float(r['wall_min']):.1f} | "
                         f"{r['world']} | "
                         + " | ".join(f"{float(r[k]):.2f}" for k in SCORES) + " |")
        mean = {k: statistics.fmean(float(r[k]) for r in group) for k in SCORES}
        spread = {k: statistics.stdev(float(r[k]) for r in group) if len(group) > 1 else 0.0
                  for k in SCORES}
        lines.append(f"| {point} | mean ± sd ({len(group)} seeds) | | | | "
                     + " | ".join(f"{mean[k]:.2f} ± {spread[k]:.2f}" for k in SCORES) + " |")
    return "\n".join(lines) + "\n"

