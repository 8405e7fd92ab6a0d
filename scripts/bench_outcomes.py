#!/usr/bin/env python3
"""Where a bench's episodes ended, per method, terrain and outcome.

    python3 scripts/bench_outcomes.py [--column max_progress_m] RUN/episodes.csv [RUN2/episodes.csv ...]

For each method of each file: one line per terrain with, for every outcome (success, timeout,
fall, policy_fault, sim_fault), the episode count and the quartiles of `distance_m` (progress
along the track from the start at the episode's end, metres), or of the column named by
--column: `max_progress_m` is the greatest progress at any step (files since session 23), which
tells a robot that stopped at a step from one that climbed it and walked back down. Every generated tile's obstacle section starts 1.5 m
after the start (terrains/track_layout.h), so time-outs at ~1.3 m that barely spread are robots
that walked up to the first obstacle and stood there until the time limit. Session 19's note and
policies/checkpoints/README.md read the seed pairs' easy benches with it.
"""
import collections
import csv
import sys

TERRAINS = ["stairs", "platform", "gap", "slope", "discrete", "beam", "stones", "barrier"]
OUTCOMES = ["success", "timeout", "fall", "policy_fault", "sim_fault"]


def quartiles(values):
    s = sorted(values)
    pick = lambda q: s[min(len(s) - 1, int(q * (len(s) - 1) + 0.5))]
    return pick(0.25), pick(0.5), pick(0.75)


def main(args):
    column = "distance_m"
    if args[:1] == ["--column"]:
        if len(args) < 2:
            sys.exit("--column needs a column name, e.g. max_progress_m")
        column, args = args[1], args[2:]
    paths = args
    if not paths:
        sys.exit(__doc__)
    for path in paths:
        try:
            rows = list(csv.DictReader(open(path, newline="")))
        except OSError as e:
            sys.exit(f"{path}: {e.strerror}")
        for needed in ("method", "terrain", "outcome", column):
            if rows and needed not in rows[0]:
                sys.exit(f"{path}: no column '{needed}'; expected a bench's episodes.csv"
                         + (" written since session 23" if needed == "max_progress_m" else ""))
        ended = collections.defaultdict(list)
        for r in rows:
            ended[(r["method"], r["terrain"], r["outcome"])].append(float(r[column]))
        for method in sorted({r["method"] for r in rows}):
            print(f"{path}: {method} ({column} quartiles)")
            terrains = TERRAINS + sorted({t for (m, t, _) in ended if m == method and t not in TERRAINS})
            for terrain in terrains:
                parts = []
                for outcome in OUTCOMES:
                    d = ended.get((method, terrain, outcome))
                    if d:
                        q1, q2, q3 = quartiles(d)
                        parts.append(f"{outcome} {len(d)}: {q1:.2f} {q2:.2f} {q3:.2f}")
                if parts:
                    print(f"  {terrain:9s} " + " | ".join(parts))


if __name__ == "__main__":
    main(sys.argv[1:])
