#!/usr/bin/env bash
# Instructions per frame of the point pipeline and of PCL's CropBox + VoxelGrid on the same cloud,
# counted by callgrind (the counts do not depend on machine load, unlike times).
#   benchmarks/perf/point_pipeline_callgrind.sh [PERF_BINARY] [FRAMES]
# PERF_BINARY defaults to build/release/perf/perf_point_pipeline, FRAMES to 50. Each case runs its
# per-frame function FRAMES times (perf_point_pipeline --frames_only=CASE) and callgrind collects
# inside that function only (--toggle-collect), so set-up is not counted.
set -euo pipefail
bin=${1:-build/release/perf/perf_point_pipeline}
frames=${2:-50}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cases=(pipeline pipeline_streaming ours_crop_voxel voxelize_point_by_point)
if "$bin" --pcl_check_only >/dev/null 2>&1; then cases+=(pcl_crop_voxel pcl_crop_voxel_copy); fi
printf '%-22s %14s\n' case 'Ir per frame'
for c in "${cases[@]}"; do
  valgrind --tool=callgrind --callgrind-out-file="$out/$c.out" --toggle-collect="*::${c}_frame(*" \
    "$bin" --frames_only="$c" --frames="$frames" >"$out/$c.stdout" 2>"$out/$c.log"
  collected=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$out/$c.log")
  printf '%-22s %14d\n' "$c" $((collected / frames))
done
