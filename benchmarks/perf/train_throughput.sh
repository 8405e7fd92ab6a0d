#!/usr/bin/env bash
# End-to-end training throughput (issue 9): env control steps per second of `unipoint train`
# for each policy kind under the paper's unified setting (policies/configs/unified.yaml: every
# sensor the kind reads, randomization and degradation on), split into the three parts of a PPO
# iteration as log.csv times them:
#   env     the environments' step (physics, sensors, rewards, resets): sim_s - policy_s
#   policy  the rollout's actor and critic forwards (no grad): policy_s
#   update  PPO's epochs over the iteration's samples: learn_s
# with 2 simulation threads and the update either on 2 OpenBLAS threads (`learn_threads: 2`) or
# on 2 data-parallel workers (`update_workers: 2`, policies/train_config.h); and how the blind
# and UniPoint runs scale from one core to two on MPI ranks instead (`mpirun -np 2`, each rank 1
# thread, half the environments each: the same run, tested by tests/policies/mpi_train_equal.sh).
# It is a benchmark, not a test: figures go to results/perf/train.{csv,md}, never into asserts.
# The first iteration of each run (allocation, first-touch) is left out of the means.
#
# usage: benchmarks/perf/train_throughput.sh [UNIPOINT] [OUT_DIR]
#   UNIPOINT  the binary (default build/release/unipoint); OUT_DIR default results/perf
#   env ENVS (default 32) environments in every perceptive run, BLIND_ENVS (default 256, its
#   training size: blind is cheap enough to measure there) in the blind runs, ITERATIONS
#   (default 3) per run,
#   KINDS (default "blind height cnn unipoint concat"), MPIEXEC (default mpirun; "" skips the
#   rank rows), WORK (scratch folder, default a new mktemp -d)
set -euo pipefail
cd "$(dirname "$0")/../.."
unipoint=${1:-build/release/unipoint}
out_dir=${2:-results/perf}
envs=${ENVS:-32}
blind_envs=${BLIND_ENVS:-256}
iterations=${ITERATIONS:-3}
kinds=${KINDS:-"blind height cnn unipoint concat"}
mpiexec=${MPIEXEC-mpirun}
work=${WORK:-$(mktemp -d)}
base=policies/configs/unified.yaml
[ -x "$unipoint" ] || { echo "train_throughput.sh: $unipoint is not an executable (build it first)" >&2; exit 2; }
[ "$iterations" -ge 2 ] || { echo "train_throughput.sh: ITERATIONS must be at least 2 (the first is left out)" >&2; exit 2; }
[ $((envs % 2)) -eq 0 ] && [ $((blind_envs % 2)) -eq 0 ] ||
  { echo "train_throughput.sh: ENVS and BLIND_ENVS must be even (the 2-rank rows split them)" >&2; exit 2; }
mkdir -p "$work" "$out_dir"
# OpenMPI refuses root unless told (containers and CI run as root; tests/CMakeLists.txt does the same)
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi

# unified.yaml with the run's environment count and threads (every other key as shipped)
config() {  # config NAME NUM_ENVS THREADS LEARN_THREADS UPDATE_WORKERS
  local f="$work/$1.yaml"
  grep -v "^update_workers:" "$base" |
    sed -e "s/^num_envs:.*/num_envs: $2/" -e "s/^threads:.*/threads: $3/" \
        -e "s/^learn_threads:.*/learn_threads: $4\nupdate_workers: $5/" \
        -e "s/^checkpoint_every:.*/checkpoint_every: 100000/" > "$f"
  grep -q "^num_envs: $2\$" "$f" && grep -q "^threads: $3\$" "$f" && grep -q "^learn_threads: $4\$" "$f" ||
    { echo "train_throughput.sh: $base no longer has top-level num_envs/threads/learn_threads keys" >&2; exit 2; }
  echo "$f"
}

csv_tmp="$out_dir/train.csv.tmp"
echo "policy,ranks,threads_per_rank,learn_threads_per_rank,update_workers_per_rank,envs_total,iterations_measured,samples_per_iteration,env_s,policy_s,update_s,iteration_s,env_steps_per_s,train_steps_per_s" > "$csv_tmp"

# run LABEL KIND RANKS THREADS LEARN WORKERS: trains ITERATIONS iterations, appends one CSV row
run() {
  local label=$1 kind=$2 ranks=$3 threads=$4 learn=$5 workers=$6
  local total=$envs
  if [ "$kind" = blind ]; then total=$blind_envs; fi
  local per_rank=$((total / ranks))
  local cfg; cfg=$(config "$label" "$per_rank" "$threads" "$learn" "$workers")
  local dir="$work/$label"
  rm -rf "$dir"
  local cmd=("$unipoint" train --policy "$kind" --config "$cfg" --iterations "$iterations" --out "$dir")
  if [ "$ranks" -gt 1 ]; then cmd=("$mpiexec" -np "$ranks" --oversubscribe "${cmd[@]}"); fi
  echo "== $label: $kind, $ranks rank(s) x $per_rank envs, $threads thread(s), OpenBLAS $learn, $workers update worker(s)" >&2
  "${cmd[@]}" > "$dir.out" 2>&1 || { tail -20 "$dir.out" >&2; echo "train_throughput.sh: $label failed (log: $dir.out)" >&2; exit 1; }
  # log.csv (rank 0): sim_s includes policy_s (ppo_trainer.cc); the 2-rank rows time rank 0,
  # whose update waits on the allreduce, so its times are the run's
  awk -F, -v kind="$kind" -v ranks="$ranks" -v threads="$threads" -v learn="$learn" -v workers="$workers" -v envs="$total" '
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    $c["iteration"] >= 1 {
      n += 1; sim += $c["sim_s"]; pol += $c["policy_s"]; upd += $c["learn_s"]
      samples = $c["env_steps"] - prev
    }
    { prev = $c["env_steps"] }
    END {
      if (n == 0) { print "no measured iterations" > "/dev/stderr"; exit 1 }
      env = (sim - pol) / n; p = pol / n; u = upd / n; it = sim / n + u
      printf "%s,%d,%d,%d,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.1f,%.1f\n", kind, ranks, threads, learn, workers, envs, n, samples, env, p, u, it, samples / (env + p), samples / it
    }' "$dir/log.csv" >> "$csv_tmp"
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
# per kind: 2 simulation threads with the update on 2 OpenBLAS threads (learn_threads 2) and on 2
# data-parallel workers (update_workers 2); then one core, and 2 MPI ranks of one thread each
for kind in $kinds; do
  run "$kind-t2" "$kind" 1 2 2 1
  run "$kind-w2" "$kind" 1 2 1 2
done
for kind in blind unipoint; do
  case " $kinds " in *" $kind "*) ;; *) continue ;; esac
  run "$kind-t1" "$kind" 1 1 1 1
  if [ -n "$mpiexec" ] && command -v "$mpiexec" > /dev/null; then run "$kind-r2" "$kind" 2 1 1 1; fi
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
mv "$csv_tmp" "$out_dir/train.csv"

# the table, with the machine and the commit beside it
{
  echo "# Training throughput (issue 9)"
  echo
  echo "Generated by \`benchmarks/perf/train_throughput.sh\` on $(date -u +%Y-%m-%dT%H:%M:%SZ):"
  echo "$("$unipoint" --version | head -1), $(nproc) CPUs ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')),"
  echo "load average $load_before before and $load_after after, OPENBLAS_THREAD_TIMEOUT ${OPENBLAS_THREAD_TIMEOUT:-unset}."
  echo "Every run: \`$base\` with"
  echo "$blind_envs environments in all (blind) or $envs (the others), $iterations iterations of 24 steps"
  echo "per environment, the first left out."
  echo
  echo "| policy | environments | ranks x threads (OpenBLAS threads, update workers) | env s | policy s | update s | per iteration s | env steps/s (rollout) | train steps/s (end to end) |"
  echo "|---|---|---|---|---|---|---|---|---|"
  awk -F, 'NR > 1 { printf "| %s | %d | %d x %d (%d, %d) | %.3f | %.3f | %.3f | %.3f | %.0f | %.0f |\n", $1, $6, $2, $3, $4, $5, $9, $10, $11, $12, $13, $14 }' "$out_dir/train.csv"
  echo
  echo "Scaling from one core (1 x 1) to two:"
  awk -F, 'NR > 1 { key = $1; if ($2 == 1 && $3 == 1) one[key] = $14; if ($2 == 1 && $3 == 2 && $5 == 1) thr[key] = $14
      if ($2 == 1 && $3 == 2 && $5 == 2) wrk[key] = $14; if ($2 == 2) mpi[key] = $14 }
    END { for (k in one) printf "- %s: threads with 2 OpenBLAS threads %.2fx, with 2 update workers %.2fx, 2 MPI ranks %.2fx\n", k, thr[k] / one[k], wrk[k] / one[k], mpi[k] / one[k] }' "$out_dir/train.csv" | sort
} > "$out_dir/train.md.tmp"
mv "$out_dir/train.md.tmp" "$out_dir/train.md"
cat "$out_dir/train.md"
