#!/usr/bin/env python3
"""How soon each sealed-room goal was declared ``unreachable``: the declaration's time
against the time the run's known area first reached 95 % of its final area (the reachable
part explored; ``cae_explore.analysis.suite.declaration_bound``), from the runs' bags.
A stricter measure than the suite table's, which sets the declaration against the
``frontier`` explorer's time on the same world; the target is 1.5x either way.

Run: tools/env.sh python tools/unreachable_bound.py RUN/bags/sealed_room_*_cae_*.bag
"""
import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cae_explore.analysis.bags import BagError, status_series  # noqa: E402
from cae_explore.analysis.suite import declaration_bound  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bags", nargs="+", type=Path)
    parser.add_argument("--share", type=float, default=0.95,
                        help="share of the final known area that counts as explored")
    parser.add_argument("--bound", type=float, default=1.5, help="the target ratio")
    args = parser.parse_args()
    print("| bag | outcome | explored (s) | declared (s) | declared / explored | within |")
    print("|---|---|---|---|---|---|")
    worst = 0.0
    for bag in args.bags:
        try:
            series, outcome = status_series(bag)
            declared, explored, ratio = declaration_bound(series, args.share)
        except (BagError, ValueError) as exc:
            parser.error(str(exc))
        worst = max(worst, ratio)
        print(f"| {bag.stem} | {outcome or 'none'} | {explored:.1f} | {declared:.1f} | "
              f"{ratio:.2f} | {'yes' if ratio <= args.bound else 'NO'} |")
    print(f"\nworst {worst:.2f} against {args.bound} ({'met' if worst <= args.bound else 'MISSED'})")


if __name__ == "__main__":
    main()
