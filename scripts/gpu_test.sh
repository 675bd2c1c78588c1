#!/usr/bin/env bash
# On the GPU machine (no package registry): builds with the CUDA backend for sm_90 from the
# headers staged by scripts/stage_deps.sh, runs every test, then the benchmarks.
#   scripts/gpu_test.sh [OUT_DIR]    (OUT_DIR receives logs and CSV; default build/gpu-out)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)  # Ninja builds named targets in parallel
cmake -S . -B build/gpu "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DTWOPHASE_SPH_DEPS_DIR="$PWD/.deps" -DTWOPHASE_SPH_WERROR=ON \
  -DTWOPHASE_SPH_ENABLE_TESTS=ON -DTWOPHASE_SPH_ENABLE_EXAMPLES=ON -DTWOPHASE_SPH_ENABLE_BENCHMARKS=ON \
  > "$out/configure.log" 2>&1 || { tail -40 "$out/configure.log"; exit 1; }
cmake --build build/gpu -j"$(nproc)" > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
ctest --test-dir build/gpu -j4 --output-on-failure 2>&1 | tee "$out/ctest.log"
