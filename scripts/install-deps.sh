#!/usr/bin/env bash
# Installs every Debian 12 package that UniPoint Bench needs to build, test and benchmark.
# Idempotent (apt-get skips what is already installed) and loud: any failure stops the script.
#   scripts/install-deps.sh               build, test and benchmark dependencies
#   scripts/install-deps.sh --with-peers  also the peer libraries the perf suite compares against (PCL)
set -euo pipefail

with_peers=0
for arg in "$@"; do
  case "$arg" in
    --with-peers) with_peers=1 ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) echo "install-deps.sh: unknown argument '$arg' (expected --with-peers)" >&2; exit 2 ;;
  esac
done

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

packages=(
  # toolchain; python3 runs the process plug-in example and its tests
  build-essential cmake ninja-build pkg-config git ca-certificates python3
  # physics, math, geometry
  libbullet-dev libeigen3-dev libassimp-dev libembree-dev
  # robot description
  liburdfdom-dev liburdfdom-headers-dev
  # neural networks: libtorch and the threaded OpenBLAS it must run on (reference BLAS is ~40x slower)
  libtorch-dev libopenblas0-pthread
  # configuration, command line, JSON; PNG for the training learning curve
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libpng-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # off-screen rendering and video
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  # distributed training and evaluation
  libopenmpi-dev openmpi-bin
  # the peer simulator the perf suite compares physics against
  libmujoco-dev
)
if [ "$with_peers" -eq 1 ]; then
  # PCL for perf_point_pipeline's VoxelGrid comparison; on Debian 12 it pulls ~255 packages
  # (~970 MB: VTK, Qt 5, a JDK, HDF5, GDAL, Boost); the rest of the build needs none of them
  packages+=(libpcl-dev)
fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${packages[@]}"

# libtorch must resolve BLAS to OpenBLAS (pthread flavour), not the reference implementation.
blas=$(update-alternatives --query libblas.so.3-x86_64-linux-gnu 2>/dev/null | awk '/^Value:/{print $2}')
case "$blas" in
  *openblas-pthread*) echo "install-deps.sh: BLAS -> $blas" ;;
  *) echo "install-deps.sh: libblas.so.3 points at '$blas', expected the openblas-pthread build" >&2; exit 1 ;;
esac
echo "install-deps.sh: all ${#packages[@]} packages installed"
