#!/usr/bin/env bash
# README command 1: installs the dependencies, builds the release preset and runs the main job on
# its small default, leaving its outputs in build/quick/ and comparing them with the committed
# run in results/quick/ (same seeds, same build: the same episodes, byte for byte).
#   scripts/quickstart.sh [--skip-install]
# The main job is `unipoint bench --protocol quick` of the untrained blind network and the
# committed blind_gait checkpoint; the other commands record what it ran on.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" != "--skip-install" ]; then
  bash scripts/install-deps.sh
fi
cmake --preset release
cmake --build --preset release

out=build/quick
reference=results/quick
# a run written before episodes.csv had max_progress_m (session 23) would resume with that column
# "nan" in its finished rows and never equal the reference: it is run again from the start
if [ -f "$out/episodes.csv" ] && ! head -1 "$out/episodes.csv" | grep -q ',max_progress_m,'; then
  echo "quickstart: $out/episodes.csv predates the max_progress_m column; running it again"
  rm -rf "$out"
fi
mkdir -p "$out"
bin=build/release/unipoint
"$bin" --version | tee "$out/version.txt"
run() { echo "+ $*" >&2; "$@"; }
run "$bin" terrain list --csv > "$out/terrain_levels.csv"
run "$bin" robot info --json > "$out/robot_info.json"
run "$bin" policy info unipoint > "$out/policy_unipoint.txt"
# --resume: a finished run is left as it is (its tables are rewritten, byte-identical), an
# interrupted one continues. A fresh clone has no build/, so its first run simulates every episode.
run "$bin" bench --protocol quick --policy blind --policy blind_gait=ckpt:policies/checkpoints/blind_gait/policy.ckpt \
  --out "$out" --threads "$(nproc)" --resume
echo "quickstart: outputs in $out/"
ls -l "$out"
# Another CPU may pick other BLAS kernels and round differently, so a difference is reported,
# not an error; on the machine that made the reference it would be a determinism bug.
if cmp -s "$out/episodes.csv" "$reference/episodes.csv"; then
  echo "quickstart: $out/episodes.csv equals the committed $reference/episodes.csv byte for byte"
else
  echo "quickstart: $out/episodes.csv differs from the committed $reference/episodes.csv:"
  diff "$reference/episodes.csv" "$out/episodes.csv" | head -20 || true
fi
