#!/usr/bin/env python3
"""How the loaded soles sit on a stairs tile, by where the sole centre is on its tread.

    python3 scripts/sole_pitch_on_stairs.py T.csv [T2.csv ...] [--first-riser-x 3.0] [--tread 0.30] [--risers 6] [--min-load 300]

T.csv are `unipoint render --trajectory` files (session 23 or later: they have <foot>_pitch_rad)
of episodes on a stairs tile. For the stance rows with more than --min-load N of normal force on
a foot, it prints the median sole pitch (rad, positive toe down; p10 and p90 beside it) and the
median ratio of the normal force's x to its z component: on the flat run-up before the first
riser, then in 5 cm bins of the sole centre's distance past the last riser on the way up.
A sole that lies toe-up across a tread's edge takes the corner's force along its own normal, so
there the ratio turns negative: the step pushes the robot back down the flight (session 23).
The defaults are the generated stairs tile's (terrains/stairs.h, terrains/track_layout.h): the
first riser 3.0 m from the tile's -x end, 0.30 m treads, 6 risers up.
"""
import argparse
import csv
import statistics
import sys

FEET = ("left_foot_link", "right_foot_link")


def rows_of(path):
    try:
        rows = list(csv.DictReader(open(path, newline="")))
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    for foot in FEET:
        for suffix in ("_contact", "_sole_x_m", "_pitch_rad", "_force_x_n", "_force_z_n"):
            if rows and foot + suffix not in rows[0]:
                sys.exit(f"{path}: no column '{foot + suffix}'; expected a render --trajectory file "
                         "written since session 23")
    return rows


def summary(name, samples):
    pitch = sorted(p for p, _ in samples)
    ratio = statistics.median(r for _, r in samples)
    return (f"{name:28s} sole pitch median {statistics.median(pitch):+.3f} rad "
            f"(p10 {pitch[len(pitch) // 10]:+.3f}, p90 {pitch[9 * len(pitch) // 10]:+.3f}), "
            f"force x/z median {ratio:+.3f}, {len(samples)} rows")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trajectories", nargs="+")
    ap.add_argument("--first-riser-x", type=float, default=3.0, help="m, tile frame")
    ap.add_argument("--tread", type=float, default=0.30, help="m")
    ap.add_argument("--risers", type=int, default=6)
    ap.add_argument("--min-load", type=float, default=300.0, help="N of normal force on the foot")
    a = ap.parse_args()
    flat, bins = [], {}
    flight_end = a.first_riser_x + (a.risers - 1) * a.tread  # the landing begins here
    for path in a.trajectories:
        for r in rows_of(path):
            for foot in FEET:
                fz = float(r[foot + "_force_z_n"])
                if float(r[foot + "_contact"]) < 0.5 or fz < a.min_load:
                    continue
                x = float(r[foot + "_sole_x_m"])
                sample = (float(r[foot + "_pitch_rad"]), float(r[foot + "_force_x_n"]) / fz)
                if x < a.first_riser_x - 0.2:  # a sole wholly on the run-up
                    flat.append(sample)
                elif a.first_riser_x <= x < flight_end:
                    past = (x - a.first_riser_x) % a.tread
                    bins.setdefault(int(past / 0.05), []).append(sample)
    if flat:
        print(summary("flat run-up", flat))
    for b in sorted(bins):
        print(summary(f"{0.05 * b:.2f}-{0.05 * (b + 1):.2f} m past a riser", bins[b]))
    if not flat and not bins:
        sys.exit("no stance rows above --min-load on the run-up or the flight")


if __name__ == "__main__":
    main()
