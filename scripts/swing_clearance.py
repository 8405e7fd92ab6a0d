#!/usr/bin/env python3
"""How high a policy lifts its feet: the peak sole clearance of each swing in trajectory CSVs.

Reads the CSVs of `unipoint render --trajectory FILE.csv` (one episode each) and, per file, splits
each foot's rows into swings: runs of rows with `<foot>_contact` 0 that begin after --after-s
seconds. A swing's peak is the largest `<foot>_clearance_m` in it (the sole centre's height over
the terrain straight below it, so over a step's edge the ground below changes under the foot).
Prints, per file, the swings' count, the median, 90th percentile and largest peak (cm) and the
mean swing duration, then the same over all files. Only swings that start before the base has
gone --run-up-m along +x from its first row (default: no limit) are counted: with 1.2, the
run-up of a generated tile (its obstacle section starts 1.5 m after the spawn), to compare gaits
on the same flat ground.

  python3 scripts/swing_clearance.py T1.csv [T2.csv ...] [--after-s 1.0] [--run-up-m 1.2]
"""
import argparse
import csv
import math
import sys


def percentile(sorted_values, q):
    """Nearest-rank percentile of an ascending list (q in [0, 1])."""
    if not sorted_values:
        return float("nan")
    rank = max(1, math.ceil(q * len(sorted_values)))
    return sorted_values[rank - 1]


def swings_of(path, after_s, run_up_m):
    """(peak clearance m, duration s) of every counted swing of every foot in one CSV."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    feet = [c[: -len("_contact")] for c in rows[0] if c.endswith("_contact")]
    if not feet:
        sys.exit(f"{path}: no '<foot>_contact' columns; written by a unipoint older than the sole columns?")
    before_x_m = float(rows[0]["x_m"]) + run_up_m
    dt = float(rows[1]["time_s"]) - float(rows[0]["time_s"]) if len(rows) > 1 else 0.0
    out = []
    for foot in feet:
        swing = None  # [start time, start base x, peak, last time]
        for r in rows:
            t = float(r["time_s"])
            if r[f"{foot}_contact"] == "0":
                clearance = float(r[f"{foot}_clearance_m"])  # "nan" over a void reads as nan
                if swing is None:
                    swing = [t, float(r["x_m"]), clearance, t]
                else:
                    if not math.isnan(clearance):
                        swing[2] = clearance if math.isnan(swing[2]) else max(swing[2], clearance)
                    swing[3] = t
            elif swing is not None:
                if swing[0] > after_s and swing[1] < before_x_m and not math.isnan(swing[2]):
                    out.append((swing[2], swing[3] - swing[0] + dt))
                swing = None
    return out


def report(name, swings):
    peaks = sorted(p for p, _ in swings)
    if not peaks:
        print(f"{name}: no swings counted")
        return
    mean_s = sum(d for _, d in swings) / len(swings)
    print(f"{name}: {len(peaks)} swings, peak clearance median {100 * percentile(peaks, 0.5):.1f} cm, "
          f"p90 {100 * percentile(peaks, 0.9):.1f} cm, max {100 * peaks[-1]:.1f} cm; mean swing {mean_s:.2f} s")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--after-s", type=float, default=1.0, help="count swings that begin after this time (s)")
    ap.add_argument("--run-up-m", type=float, default=math.inf,
                    help="count swings that begin before the base has gone this far along +x (m)")
    a = ap.parse_args()
    everything = []
    for path in a.csv:
        s = swings_of(path, a.after_s, a.run_up_m)
        report(path, s)
        everything += s
    if len(a.csv) > 1:
        report("all", everything)


if __name__ == "__main__":
    main()
