#!/usr/bin/env bash
# One-stop set-up for a fresh Debian 12 machine (run as root, or with sudo available):
#   bash tools/setup.sh run    install what is missing, build, run the default pipeline
#   bash tools/setup.sh test   install what is missing, build, run the whole test suite
# Environment: BUILD_DIR (default build), JOBS (default: number of cores).
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
if [[ "$mode" != run && "$mode" != test ]]; then
  echo "usage: bash tools/setup.sh run|test" >&2
  exit 2
fi
BUILD_DIR=${BUILD_DIR:-build}
# Lets ccache share results between clones in different folders.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
JOBS=${JOBS:-$(nproc)}

# Every system package the project needs, all from Debian 12.
PACKAGES=(
  cmake ninja-build g++ ccache pkg-config git python3
  libyaml-cpp-dev libeigen3-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libcli11-dev
  libopencv-dev libembree-dev libpcl-dev liboctomap-dev libompl-dev
  libnlopt-cxx-dev libceres-dev libtbb-dev
  catch2 libbenchmark-dev clang libclang-rt-14-dev
  python3-numpy python3-torch python3-onnx python3-yaml
  slurm-wlm munge
  librosbag-dev librosbag-storage-dev libroscpp-core-dev libsensor-msgs-dev libgeometry-msgs-dev
  libnav-msgs-dev libtf2-msgs-dev libvisualization-msgs-dev python3-rosbag python3-sensor-msgs
  python3-geometry-msgs python3-nav-msgs python3-tf2-msgs
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$BUILD_DIR" -j "$JOBS"

if [[ "$mode" == run ]]; then
  # The main job: the richest pipeline on the embedded default world (no downloads).
  pipeline=$(cat pipelines/DEFAULT)
  "$BUILD_DIR/bin/augplan" run "pipelines/$pipeline" --output-dir out/default --threads "$JOBS"
  echo "results in out/default"
else
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
fi
