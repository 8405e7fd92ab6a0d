#!/usr/bin/env bash
# `mpirun -np 2 unipoint train` with n environments per rank is the 1-process run with 2n
# environments (issue 9): rank r steps the run's environments r*n .. r*n+n-1 with their seeds,
# terrain types and curriculum draws, and the update splits each minibatch of the 2n-environment
# run by rank and weights the ranks' gradients by their share (policies/ppo_trainer.cc). One
# iteration of 2 steps, so both runs step the same rollouts (the policy's forward on n rows instead
# of 2n may differ in the last bit, and over more steps contact physics amplifies that: with 4
# steps the rewards already differ at ~1e-6); what differs then is the order of floating-point
# sums (gradients and statistics summed over ranks), hence a tolerance:
#   - policy.ckpt: the two networks' outputs (mean actions, log-std, values) on a fixed batch of
#     observations agree to CKPT_TOL (policy_ckpt_diff);
#   - log.csv row 1: env_steps exactly; rewards, episode and curriculum columns, losses, KL, clip
#     fraction, learning rate and action std to |a - b| <= LOG_RTOL * max(|a|, |b|) + LOG_ATOL.
# usage: mpi_train_equal.sh UNIPOINT MPIEXEC POLICY_CKPT_DIFF WORKDIR
set -euo pipefail
unipoint=$1 mpiexec=$2 ckpt_diff=$3 work=$4
CKPT_TOL=${CKPT_TOL:-1e-5}
LOG_RTOL=${LOG_RTOL:-1e-4}
LOG_ATOL=${LOG_ATOL:-1e-6}
rm -rf "$work" && mkdir -p "$work"
# n = 4 per rank: the 8 environments cover the 8 terrain types once, so rank 1 walks types 4..7;
# 8 x 2 samples in 4 minibatches of 4, 2 epochs: the ranks' shares vary by minibatch (0 to 4)
for n in 4 8; do
  cat > "$work/n$n.yaml" <<YAML
num_envs: $n
threads: 1
checkpoint_every: 1
ppo:
  steps_per_env: 2
  epochs: 2
  minibatches: 4
YAML
done
"$mpiexec" -np 2 --oversubscribe "$unipoint" train --policy blind --config "$work/n4.yaml" \
  --iterations 1 --out "$work/two" > "$work/two.out" 2>&1 || { cat "$work/two.out"; echo "FAILED: the 2-rank run"; exit 1; }
"$unipoint" train --policy blind --config "$work/n8.yaml" --iterations 1 --out "$work/one" \
  > "$work/one.out" 2>&1 || { cat "$work/one.out"; echo "FAILED: the 1-process run"; exit 1; }

status=0
echo "policy.ckpt, 2 ranks x 4 envs vs 1 process x 8 envs (tolerance $CKPT_TOL):"
"$ckpt_diff" "$work/two/policy.ckpt" "$work/one/policy.ckpt" "$CKPT_TOL" || status=1

echo "log.csv row 1 (|a - b| <= $LOG_RTOL max(|a|,|b|) + $LOG_ATOL):"
awk -F, -v rtol="$LOG_RTOL" -v atol="$LOG_ATOL" '
  function abs(x) { return x < 0 ? -x : x }
  function isnan(x) { return x == "nan" || x == "-nan" || x == "NaN" }
  FNR == 1 { for (i = 1; i <= NF; ++i) col[FILENAME, $i] = i; if (!names) { names = $0 } ; next }
  FNR == 2 { row[FILENAME] = $0 }
  END {
    split(names, name, ","); f1 = ARGV[1]; f2 = ARGV[2]
    split(row[f1], a, ","); split(row[f2], b, ",")
    bad = 0; checked = 0
    for (k = 1; k in name; ++k) {
      c = name[k]
      if (c ~ /^(iteration|wall_time_s|sim_s|policy_s|learn_s|sim_steps_per_s|train_steps_per_s)$/) continue
      if (!((f2, c) in col)) { print "FAILED: column " c " missing in " f2; bad = 1; continue }
      x = a[col[f1, c]]; y = b[col[f2, c]]; ++checked
      if (isnan(x) || isnan(y)) { if (!(isnan(x) && isnan(y))) { print "FAILED: " c ": " x " vs " y; bad = 1 }; continue }
      d = abs(x - y); m = abs(x) > abs(y) ? abs(x) : abs(y)
      lim = c == "env_steps" ? 0 : rtol * m + atol
      if (d > lim) { printf "FAILED: %s: %s (2 ranks) vs %s (1 process), |diff| %.3g > %.3g\n", c, x, y, d, lim; bad = 1 }
      else if (d > 0) printf "  %-28s |diff| %.3g (of %.6g)\n", c, d, m
    }
    printf "  %d columns compared, the others equal\n", checked
    exit bad
  }' "$work/two/log.csv" "$work/one/log.csv" || status=1

[[ $status -eq 0 ]] && echo "mpi train: 2 ranks x 4 envs == 1 process x 8 envs to tolerance"
exit $status
