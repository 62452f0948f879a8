#!/usr/bin/env bash
# Installs every Debian package ompl_pushr needs, then configures and builds it into build/.
# Usage: scripts/setup.sh [--no-install] [extra cmake arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
    build-essential cmake ninja-build pkg-config
    libompl-dev libfcl-dev libccd-dev libeigen3-dev
    libboost-dev libboost-program-options-dev
    # Debian's omplConfig.cmake links these three but libompl-dev does not depend on them.
    libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
    libyaml-cpp-dev nlohmann-json3-dev
    libgtest-dev
    # Benchmark logs -> Planner Arena database (ompl_benchmark_statistics), its plots, the `docs` target.
    ompl-demos
    python3-matplotlib
    doxygen
    # Slurm and munge: scripts/slurm/ablation.sbatch and its private one-node cluster test (tests/slurm).
    slurm-wlm
    munge
    # ROS 1 for hw_bridge's nodes and their tests (without them the bridge library builds alone): roscpp and the
    # messages, gencpp (with Debian's python3-genmsg and std_msgs' .msg files) for ackermann_msgs, and rosmaster.
    libroscpp-dev libgeometry-msgs-dev libstd-msgs-dev libros-rosgraph-msgs-dev
    python3-gencpp python3-genmsg ros-std-msgs
    ros-core
)

if [[ "${1:-}" == "--no-install" ]]; then
    shift
else
    sudo=""
    if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
    echo "setup: installing ${#packages[@]} Debian packages" >&2
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$jobs"
echo "setup: built into build/ (try ./build/bin/pushr)" >&2
