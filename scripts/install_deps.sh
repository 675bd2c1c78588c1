#!/usr/bin/env bash
# Installs what building and testing twophase_sph needs on a fresh Debian 12 machine (apt-get only).
# The CUDA toolkit (nvcc, thrust, cub) is expected in /usr/local/cuda, as on the project's machines.
#   scripts/install_deps.sh [--ci]    (--ci: also clang-format-14 for scripts/check_format.sh)
set -euo pipefail
pkgs=(cmake g++ gcc make ninja-build ccache libeigen3-dev catch2 libomp-dev libhdf5-dev python3-h5py python3-numpy libopenmpi-dev openmpi-bin)
[ "${1:-}" = --ci ] && pkgs+=(clang-format-14)
missing=()
for p in "${pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: apt-get install ${missing[*]}"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
if [ ! -f /usr/local/cuda/lib64/cmake/thrust/thrust-config.cmake ]; then
  echo "install_deps: thrust (CCCL) not found under /usr/local/cuda; install the CUDA Toolkit 13" >&2
  exit 1
fi
