#!/usr/bin/env python3
"""The exploration suite's table from a bench of it (``cae_explore.analysis.suite``).

Run: tools/env.sh python tools/score_suite.py RUN/results.csv [--suite worlds/suite/suite.csv]
     > table.md
"""
import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cae_explore.analysis.suite import read_csv, suite_table  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, help="a bench's results.csv")
    parser.add_argument("--suite", type=Path, default=REPO / "worlds" / "suite" / "suite.csv")
    args = parser.parse_args()
    try:
        print(suite_table(read_csv(args.results), read_csv(args.suite)), end="")
    except (OSError, ValueError, KeyError) as exc:
        parser.error(str(exc))


if __name__ == "__main__":
    main()
