#!/usr/bin/env bash
# A short GPU check for when GPU time is scarce: builds a chosen set of test targets and the
# neighbour benchmark with the CUDA backend, runs them, and the benchmark at a few sizes.
#   scripts/gpu_quick.sh OUT_DIR [targets...]
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}; shift || true
targets=${*:-core_test_particle_set neighbours_test_cell_list kernels_test_wendland_c2 validation_test_restart validation_test_dam_break_2d}
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)  # Ninja builds named targets in parallel
cmake -S . -B build/gpu "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DTWOPHASE_SPH_DEPS_DIR="$PWD/.deps" -DTWOPHASE_SPH_ENABLE_TESTS=ON -DTWOPHASE_SPH_ENABLE_BENCHMARKS=ON \
  > "$out/configure.log" 2>&1 || { tail -30 "$out/configure.log"; exit 1; }
cmake --build build/gpu -j"$(nproc)" --target $targets neighbour_benchmark > "$out/build.log" 2>&1 \
  || { grep -E 'error' -A5 "$out/build.log" | head -40; exit 1; }
for t in $targets; do
  case $t in
    validation_*) build/gpu/tests/$t "~[full]" 2>&1 | tail -3 | tee -a "$out/tests.log" ;;
    *) build/gpu/tests/$t 2>&1 | tail -3 | tee -a "$out/tests.log" ;;
  esac
  echo "== $t rc=${PIPESTATUS[0]}" | tee -a "$out/tests.log"
done
build/gpu/benchmarks/neighbour_benchmark --sizes 10000,100000,1000000,10000000 --repeats 3 --out "$out/neighbours_gpu.csv" 2>&1 | tail -34
