#!/usr/bin/env bash
# ThreadSanitizer over the PPO update's threads (docs/training.md, "Update workers"): compiles the
# files that run the update (policies/ppo_trainer.cc, networks.cc, ... and the stress tool
# benchmarks/perf/train_update_stress.cc) with -fsanitize=thread, links them with the release
# build's other libraries (uninstrumented: the simulation, Embree, Bullet, libtorch), trains
# 2 iterations of 16 environments, and fails if any report names a file of policies/.
#
# Reports inside Embree (scene builds and releases on its own threads, whose synchronization is
# not instrumented) are expected: counted, not failed on. libtorch and OpenBLAS are not
# instrumented either, so a race inside them goes unseen. The check found the
# race that stopped two UniPoint runs: before the fix (557198d) 22 of 45 reports named
# networks.cc:186, where each update worker's forward assigned one shared tensor.
#
# usage: scripts/tsan_update_check.sh [POLICY] [CONFIG]   (defaults: unipoint,
#   policies/configs/perceptive_upright.yaml); needs build/release (cmake --preset release &&
#   cmake --build build/release). ~4 min of compiling and ~4 min of running on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
policy=${1:-unipoint}
config=${2:-policies/configs/perceptive_upright.yaml}
root=$PWD
release=$root/build/release
out=$root/build/tsan-update
[ -f "$release/build.ninja" ] || { echo "tsan_update_check.sh: configure and build build/release first" >&2; exit 2; }
cmake --build "$release" --target train_update_stress >/dev/null
mkdir -p "$out"
rm -rf "$out/run"
cd "$release"  # the commands below are the release build's, relative to its folder

# the release build's compile line of ppo_trainer.cc (torch's include paths and definitions are
# the policies library's) with -O1 -g -fsanitize=thread for its optimization and no -Werror
compile=$(ninja -t commands perf/train_update_stress | grep -F -- "-c $root/policies/ppo_trainer.cc" |
          sed -e 's/ -o [^ ]* -c .*$//' -e 's/ -MD -MT [^ ]* -MF [^ ]*//' -e 's/ -Werror//' \
              -e 's/ -O[0-3s] / -O1 -g -fsanitize=thread /')
[ -n "$compile" ] || { echo "tsan_update_check.sh: no compile line for ppo_trainer.cc in $release" >&2; exit 2; }
objects=""
for src in policies/ppo_trainer.cc policies/ppo_loss.cc policies/networks.cc policies/torch_policies.cc \
           policies/torch_runtime.cc benchmarks/perf/train_update_stress.cc; do
  obj="$out/$(basename "$src" .cc).o"
  eval "$compile -o $obj -c $root/$src"
  objects="$objects $obj"
done
# the release link line of the stress tool with its own object replaced by the instrumented ones
# (the linker takes every symbol they define from them, not from libunipoint_policies.a)
link=$(ninja -t commands perf/train_update_stress | tail -1 | sed -e 's/^: && //' -e 's/ && :$//' \
       -e "s|^\([^ ]*\) .* -o perf/train_update_stress |\1 -fsanitize=thread $objects -o $out/train_update_stress |")
eval "$link"
cd "$root"

log="$out/tsan.log"
set +e
TSAN_OPTIONS="halt_on_error=0 report_signal_unsafe=0" "$out/train_update_stress" --policy "$policy" \
  --config "$config" --iterations 2 --num-envs 16 --out "$out/run" >"$log" 2>&1
rc=$?
set -e
reports=$(grep -c "WARNING: ThreadSanitizer" "$log" || true)
# a report is ours when a frame is in policies/ and none in Embree (whose reports pass through
# the trainer's frames: it builds the environments)
ours=$(awk 'function end() { if (hit && !embree) n++; hit = 0; embree = 0 }
            /WARNING: ThreadSanitizer/ { end() }
            /\/policies\/[a-z_]+\.cc:[0-9]+/ { hit = 1 }
            /libembree/ { embree = 1 }
            END { end(); print n + 0 }' "$log")
echo "tsan_update_check.sh: $reports ThreadSanitizer reports, $ours naming policies/ (log: $log, run rc $rc)"
if ! grep -q "no failure" "$log"; then
  echo "tsan_update_check.sh: the stress run did not finish" >&2
  tail -5 "$log" >&2
  exit 1
fi
[ "$ours" -eq 0 ] || { echo "tsan_update_check.sh: a data race in the update's own code (see $log)" >&2; exit 1; }
