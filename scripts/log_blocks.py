#!/usr/bin/env python3
"""Block summaries of a training run's log.csv (docs/training.md, "The run folder").

    python3 scripts/log_blocks.py RUN/log.csv [BLOCK_ITERATIONS=100]

Prints one line per block of iterations: the episode-weighted fall rate and episode length
(each iteration's value weighted by its `episodes`, iterations without a finished episode
skipped, as the training card does), then the iteration means of the weighted per-step reward
terms that matter for walking, the action std, the learning rate and the end-to-end steps/s.
The tables of policies/checkpoints/README.md were made with it.
"""
import csv
import math
import sys

MEANS = [("lin_vel_xy", "reward_lin_vel_xy"), ("yaw_rate", "reward_yaw_rate"),
         ("level", "mean_level"), ("gait_contact", "reward_gait_contact"),
         ("air_time", "reward_feet_air_time"), ("joint_ref", "reward_gait_joint_reference"),
         ("joint_dev", "reward_joint_deviation"), ("sole_flush", "reward_sole_flush"),
         ("orientation", "reward_base_orientation"),
         ("std", "action_std"), ("lr", "learning_rate"), ("steps/s", "train_steps_per_s")]
WEIGHTED = [("falls", "fall_rate"), ("length_s", "mean_episode_length_s")]


def number(text):
    try:
        value = float(text)
    except ValueError:
        return math.nan
    return value


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.strip())
    path = sys.argv[1]
    block = int(sys.argv[2]) if len(sys.argv) == 3 else 100
    if block < 1:
        sys.exit(f"{path}: the block size must be at least 1 iteration, got {block}")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{path}: cannot be read ({e.strerror})")
    if not rows:
        sys.exit(f"{path}: no iterations logged")
    present = set(rows[0])
    for needed in ("iteration", "episodes"):
        if needed not in present:
            sys.exit(f"{path}: no column '{needed}' (is this a unipoint train log.csv?)")
    weighted = [(name, col) for name, col in WEIGHTED if col in present]
    means = [(name, col) for name, col in MEANS if col in present]
    print("iterations " + " ".join(f"{name:>12}" for name, _ in weighted + means))
    for start in range(0, len(rows), block):
        rs = rows[start:start + block]
        cells = []
        for _, col in weighted:
            pairs = [(number(r[col]), number(r["episodes"])) for r in rs]
            pairs = [(v, n) for v, n in pairs if n > 0 and not math.isnan(v)]
            total = sum(n for _, n in pairs)
            cells.append(sum(v * n for v, n in pairs) / total if total else math.nan)
        for _, col in means:
            values = [number(r[col]) for r in rs]
            values = [v for v in values if not math.isnan(v)]
            cells.append(sum(values) / len(values) if values else math.nan)
        span = f"{rs[0]['iteration']}-{rs[-1]['iteration']}"
        print(f"{span:>10} " + " ".join(f"{c:12.4g}" for c in cells))


if __name__ == "__main__":
    main()
