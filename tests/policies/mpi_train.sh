#!/usr/bin/env bash
# `mpirun -np 2 unipoint train` trains one policy over two ranks: each rank steps its own
# environments, gradients are averaged (the trainer checks at every checkpoint that the ranks'
# weights agree and fails otherwise), and rank 0 alone writes a log that counts both ranks' steps.
# Then a 2-rank resume: 1 iteration, stop, resume to 2 equals the uninterrupted 2 iterations in
# every logged number but timings (each rank's running episodes are gathered into the state and
# replayed on their own rank).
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
sed 's/^checkpoint_every: 1$/checkpoint_every: 2/' "$work/tiny.yaml" > "$work/straight.yaml"
"$mpiexec" -np 2 --oversubscribe "$unipoint" train --policy blind --config "$work/straight.yaml" \
  --iterations 2 --out "$work/straight"
"$mpiexec" -np 2 --oversubscribe "$unipoint" train --policy blind --config "$work/straight.yaml" \
  --iterations 1 --out "$work/resumed"
"$mpiexec" -np 2 --oversubscribe "$unipoint" train --resume "$work/resumed" --iterations 2
# every column but the timings
strip() { awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i)
                               keep[i] = $i !~ /^(wall_time_s|sim_s|policy_s|learn_s|sim_steps_per_s|train_steps_per_s)$/ }
                   { out = ""; for (i = 1; i <= NF; ++i) if (keep[i]) out = out $i ","; print out }' "$1"; }
if ! diff <(strip "$work/straight/log.csv") <(strip "$work/resumed/log.csv"); then
  echo "FAILED: 2 ranks, 1 + 1 resumed iterations differ from 2 uninterrupted ones"; exit 1
fi
echo "mpi train: 2 ranks, $steps env steps, weights agreed at every checkpoint; 1 + 1 resumed == 2"
