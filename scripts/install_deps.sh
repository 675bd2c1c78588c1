#!/usr/bin/env bash
# Installs what building and testing twophase_sph needs on a fresh Debian 12 machine (apt-get only).
# The CUDA toolkit (nvcc, thrust, cub) is expected in /usr/local/cuda, as on the project's machines.
#   scripts/install_deps.sh [--ci]    (--ci: also clang-format-14 for scripts/check_format.sh, and
#                                      python3-paraview and xvfb for the ParaView render test, which is
#                                      skipped without pvpython and xvfb-run)
set -euo pipefail
pkgs=(cmake g++ gcc make ninja-build ccache libeigen3-dev catch2 libomp-dev libhdf5-dev python3-h5py python3-numpy libopenmpi-dev openmpi-bin
      python3-matplotlib python3-pil libcli11-dev nlohmann-json3-dev)
[ "${1:-}" = --ci ] && pkgs+=(clang-format-14 python3-paraview xvfb)
missing=()
for p in "${pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: apt-get install ${missing[*]}"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
# thrust: the CUDA Toolkit's (CCCL, every backend) if there is one, else Debian's libthrust-dev and
# libcub-dev (thrust 1.17, /usr/share/cmake/thrust: the host backends OMP and CPP only).
pick_thrust_source() {
  if [ -f /usr/local/cuda/lib64/cmake/thrust/thrust-config.cmake ]; then
    echo "install_deps: thrust from the CUDA Toolkit in /usr/local/cuda"
    return
  fi
  if ! dpkg -s libthrust-dev >/dev/null 2>&1 || ! dpkg -s libcub-dev >/dev/null 2>&1; then
    echo "install_deps: no CUDA Toolkit in /usr/local/cuda: apt-get install libthrust-dev libcub-dev (host backends only)"
    local sudo=""; [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq libthrust-dev libcub-dev >/dev/null
  fi
  if [ ! -f /usr/share/cmake/thrust/thrust-config.cmake ]; then
    echo "install_deps: thrust not found (neither /usr/local/cuda nor libthrust-dev); install the CUDA Toolkit 13" >&2
    exit 1
  fi
  echo "install_deps: thrust from Debian's libthrust-dev: build with -DTWOPHASE_SPH_DEVICE_SYSTEM=OMP (or CPP)"
}
pick_thrust_source
