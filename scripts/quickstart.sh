#!/usr/bin/env bash
# README command 1: installs the dependencies, builds the release preset and runs the main job on
# its small default, leaving its outputs in results/quick/.
#   scripts/quickstart.sh [--skip-install]
# The main job is `unipoint bench --protocol quick`; the other commands record what it ran on.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" != "--skip-install" ]; then
  bash scripts/install-deps.sh
fi
cmake --preset release
cmake --build --preset release

out=results/quick
mkdir -p "$out"
bin=build/release/unipoint
"$bin" --version | tee "$out/version.txt"
run() { echo "+ $*" >&2; "$@"; }
run "$bin" terrain list --csv > "$out/terrain_levels.csv"
run "$bin" robot info --json > "$out/robot_info.json"
run "$bin" policy info unipoint > "$out/policy_unipoint.txt"
# --resume: a finished run is left as it is (its tables are rewritten, byte-identical), an
# interrupted one continues
run "$bin" bench --protocol quick --out "$out" --threads "$(nproc)" --resume
echo "quickstart: outputs in $out/"
ls -l "$out"
