#!/usr/bin/env python3
"""Where an episode got to, not only where it ended: one line per trajectory CSV.

Reads the CSVs of `unipoint render --trajectory FILE.csv` (one episode each) and prints, per file:
the greatest progress of the base along +x from its first row and when it was reached, the
progress at the end (what the benchmark's distance_m records), the highest ground a foot stood on
(sole height minus clearance, over the rows where the foot touched the ground), the slowest
forward velocity after the greatest progress (negative: it walked back), and the mean pitch of
the base (positive nose down). Session 22 found with it that the time-outs on 3 cm stairs climb
2-5 treads and then walk back down, which the benchmark's distance alone hides.

  python3 scripts/trajectory_summary.py T1.csv [T2.csv ...]
"""
import csv
import math
import os
import sys


def summary(path):
    if not os.path.isfile(path):
        sys.exit(f"{path}: no such trajectory CSV")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    for column in ("x_m", "vx_mps", "pitch_rad"):
        if column not in rows[0]:
            sys.exit(f"{path}: no column {column} (pitch_rad: a trajectory written before session 22?)")
    feet = [c[: -len("_contact")] for c in rows[0] if c.endswith("_contact")]
    x0 = float(rows[0]["x_m"])
    progress = [float(r["x_m"]) - x0 for r in rows]
    best = max(range(len(rows)), key=lambda i: progress[i])
    ground = -math.inf
    for r in rows:
        for foot in feet:
            clearance = r[foot + "_clearance_m"]
            if r[foot + "_contact"] == "1" and clearance != "nan":
                ground = max(ground, float(r[foot + "_sole_z_m"]) - float(clearance))
    after = [float(r["vx_mps"]) for r in rows[best:]]
    pitch = sum(float(r["pitch_rad"]) for r in rows) / len(rows)
    return (f"{path}: greatest progress {progress[best]:.2f} m at {float(rows[best]['time_s']):.2f} s, "
            f"end {progress[-1]:.2f} m, highest ground stood on {ground:.3f} m, "
            f"slowest vx after it {min(after):+.2f} m/s, mean pitch {pitch:+.3f} rad")


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) >= 2 else 2)
    for path in sys.argv[1:]:
        print(summary(path))


if __name__ == "__main__":
    main()
