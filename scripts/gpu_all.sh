#!/usr/bin/env bash
# Everything in one time-boxed run on a GPU machine (default budget 570 s): CUDA build (sm_90) of tests, examples and benchmarks; every
# non-`full` test; the neighbour benchmark up to 10^7 particles; the 3D dam-break throughput
# benchmark up to tens of millions of particles. Logs and CSV go to OUT_DIR.
#   scripts/gpu_all.sh OUT_DIR [budget_seconds]
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}; budget=${2:-570}
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv,noheader | tee "$out/gpu.txt"
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)  # Ninja builds named targets in parallel
cmake -S . -B build/gpu "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DTWOPHASE_SPH_DEPS_DIR="$PWD/.deps" -DTWOPHASE_SPH_WERROR=ON \
  -DTWOPHASE_SPH_ENABLE_TESTS=ON -DTWOPHASE_SPH_ENABLE_EXAMPLES=ON -DTWOPHASE_SPH_ENABLE_BENCHMARKS=ON \
  > "$out/configure.log" 2>&1 || { tail -40 "$out/configure.log"; exit 1; }
cmake --build build/gpu -j"$(nproc)" > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
echo "== built in $(( $(date +%s) - start )) s"
timeout $(( $(left) - 200 )) ctest --test-dir build/gpu -LE full -j4 --timeout 200 --output-on-failure > "$out/ctest.log" 2>&1
echo "== ctest rc=$? at $(( $(date +%s) - start )) s"; grep -E "tests passed|Failed|\*\*\*" "$out/ctest.log" | head -20
[ "${GPU_SKIP_BENCH:-0}" = 1 ] && exit 0
timeout $(( $(left) / 3 )) build/gpu/benchmarks/neighbour_benchmark --sizes 100000,1000000,10000000 --dims 2,3 --repeats 5 \
  --out "$out/neighbours_gpu.csv" > "$out/neighbours.log" 2>&1; echo "== neighbours rc=$? at $(( $(date +%s) - start )) s"
timeout $(( $(left) - 10 )) build/gpu/benchmarks/dam_break_3d_benchmark --dx ${GPU_DAM_DX:-0.02,0.01,0.006,0.004,0.003} --h-over-dx 1.3 \
  --steps 50 --warmup 5 --out "$out/dam_break_3d_gpu.csv" > "$out/dam_break.log" 2>&1; echo "== dam break rc=$? at $(( $(date +%s) - start )) s"
cat "$out/neighbours_gpu.csv" "$out/dam_break_3d_gpu.csv" 2>/dev/null
