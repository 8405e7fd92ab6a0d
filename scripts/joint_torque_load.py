#!/usr/bin/env python3
"""How hard each joint works: |torque| / peak torque of every driven joint in trajectory CSVs.

Reads the CSVs of `unipoint render --trajectory FILE.csv` (one episode each; the `tau_<joint>_nm`
columns) and the robot's robot.yaml (each driven joint's actuator type and its
`torque_speed.peak_torque`). Over the rows whose base x lies in [--x-from, --x-to) m (default: all
rows), prints per joint the median, 95th percentile and largest |tau| / peak, and the share of rows
at 95 % of peak or more, joints sorted by their 95th percentile. A policy that fails to climb with
every joint far below its peak is not held back by its motors (session 22: the height low start on
the 11 % slope and the 3 cm stairs, knees and ankles at p95 0.4-0.6).

  python3 scripts/joint_torque_load.py T1.csv [T2.csv ...] [--x-from 2.9] [--x-to 4.0]
        [--robot robots/dr02/robot.yaml] [--top 12]
"""
import argparse
import csv
import math
import os
import re
import sys


def percentile(sorted_values, q):
    """Nearest-rank percentile of an ascending list (q in [0, 1])."""
    if not sorted_values:
        return float("nan")
    rank = max(1, math.ceil(q * len(sorted_values)))
    return sorted_values[rank - 1]


def peak_torques(robot_yaml):
    """{driven joint name: peak torque (N m)} from robot.yaml's actuator_types and driven_joints."""
    try:
        text = open(robot_yaml).read()
    except OSError as e:
        sys.exit(f"{robot_yaml}: cannot read the robot description ({e.strerror})")
    peaks_by_type = {m.group(1): float(m.group(2)) for m in
                     re.finditer(r"^\s+(\w+):\s*\{.*peak_torque:\s*([0-9.]+)", text, re.M)}
    section = text.split("driven_joints:", 1)
    if len(section) != 2:
        sys.exit(f"{robot_yaml}: no 'driven_joints:' list")
    section = section[1].split("\n\n", 1)[0]
    joints = {}
    for m in re.finditer(r"name:\s*(\w+),\s*actuator:\s*(\w+)", section):
        name, actuator = m.groups()
        if actuator not in peaks_by_type:
            sys.exit(f"{robot_yaml}: joint {name}: actuator '{actuator}' has no torque_speed.peak_torque")
        joints[name] = peaks_by_type[actuator]
    if not joints:
        sys.exit(f"{robot_yaml}: no driven joints read")
    return joints


def main():
    default_robot = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "robots", "dr02", "robot.yaml")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--x-from", type=float, default=-math.inf, help="rows whose base x is at least this (m)")
    ap.add_argument("--x-to", type=float, default=math.inf, help="rows whose base x is below this (m)")
    ap.add_argument("--robot", default=default_robot, help="the robot.yaml the episodes ran with")
    ap.add_argument("--top", type=int, default=12, help="print the N joints with the highest p95")
    a = ap.parse_args()
    peaks = peak_torques(a.robot)
    load = {name: [] for name in peaks}
    rows_used = 0
    for path in a.csv:
        if not os.path.isfile(path):
            sys.exit(f"{path}: no such trajectory CSV")
        with open(path) as f:
            reader = csv.DictReader(f)
            missing = [n for n in peaks if f"tau_{n}_nm" not in reader.fieldnames]
            if missing:
                sys.exit(f"{path}: no column tau_{missing[0]}_nm (a trajectory written before session 22?)")
            for r in reader:
                if not a.x_from <= float(r["x_m"]) < a.x_to:
                    continue
                rows_used += 1
                for name, peak in peaks.items():
                    load[name].append(abs(float(r[f"tau_{name}_nm"])) / peak)
    if rows_used == 0:
        sys.exit("no rows with base x in the window")
    print(f"{rows_used} rows of {len(a.csv)} file(s); |tau| / peak torque")
    table = []
    for name, values in load.items():
        values.sort()
        saturated = sum(v >= 0.95 for v in values) / len(values)
        table.append((percentile(values, 0.95), name, percentile(values, 0.5), values[-1], saturated))
    for p95, name, p50, top, saturated in sorted(table, reverse=True)[: a.top]:
        print(f"  {name:28s} p50 {p50:.2f}  p95 {p95:.2f}  max {top:.2f}  at >= 95 %: {100 * saturated:4.1f} %")


if __name__ == "__main__":
    main()
