#!/usr/bin/env bash
# `mpirun -np 2 unipoint train` trains one policy over two ranks: each rank steps its own
# environments, gradients are averaged (the trainer checks at every checkpoint that the ranks'
# weights agree and fails otherwise), and rank 0 alone writes a log that counts both ranks' steps.
# usage: mpi_train.sh UNIPOINT MPIEXEC WORKDIR
set -euo pipefail
unipoint=$1 mpiexec=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cat > "$work/tiny.yaml" <<'YAML'
num_envs: 4
threads: 1
checkpoint_every: 1
ppo:
  steps_per_env: 8
  epochs: 1
YAML
"$mpiexec" -np 2 --oversubscribe "$unipoint" train --policy blind --config "$work/tiny.yaml" \
  --iterations 2 --out "$work/run"
log="$work/run/log.csv"
[[ -f "$work/run/policy.ckpt" ]] || { echo "FAILED: no checkpoint"; exit 1; }
rows=$(($(wc -l < "$log") - 1))
[[ $rows -eq 2 ]] || { echo "FAILED: log has $rows rows, expected 2 (rank 0 alone writes)"; exit 1; }
# 2 ranks x 4 envs x 8 steps per iteration
steps=$(tail -n 1 "$log" | cut -d, -f2)
[[ $steps -eq 128 ]] || { echo "FAILED: env_steps $steps after 2 iterations, expected 128"; exit 1; }
grep -q "2 MPI ranks" "$work/run/training_card.md" || { echo "FAILED: the card does not say 2 ranks"; exit 1; }
echo "mpi train: 2 ranks, $steps env steps, weights agreed at every checkpoint"
