#!/usr/bin/env bash
# One GPU call for the performance issue: ceilings, the batched against the unbatched neighbour
# loop, and an Nsight Compute profile of the rates kernels.
#   scripts/gpu_profile.sh OUT_DIR [budget_s]      (carry .deps, staged by scripts/stage_deps.sh,
#                                                   or .gpubin from scripts/gpu_prebuild.sh: no compiling)
# Writes into OUT_DIR: gpu.txt, ceilings.csv, throughput.csv (dam_break_3d_benchmark rows, column
# physics suffixed _batched for the TWOPHASE_SPH_NEIGHBOUR_BATCH=8 build), ncu_rates.csv (one
# rates launch of each physics: speed of light, occupancy, launch statistics, warp states) and
# roofline.md (benchmarks/roofline/roofline.py on the two CSVs, when python3 is there), and
# accuracy_gpu.csv (accuracy_benchmark, float, when staged and time is left).
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}; budget=${2:-540}
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
mkdir -p "$out"
export TWOPHASE_SPH_TEST_DATA="$PWD/tests/data"  # the accuracy benchmark reads the dam-break data there
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
if [ -x .gpubin/ceilings_benchmark ] && [ -x .gpubin/dam_break_3d_benchmark ] && [ -x .gpubin/dam_break_3d_benchmark_batched ]; then
  bin=.gpubin  # staged by scripts/gpu_prebuild.sh (carry .gpubin): nothing to compile here
  echo "== prebuilt binaries of $(head -1 .gpubin/commit.txt)"
else
  gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
  cmake -S . -B build/gpu "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA -DCMAKE_CUDA_ARCHITECTURES=90 \
    -DTWOPHASE_SPH_DEPS_DIR="$PWD/.deps" -DTWOPHASE_SPH_WERROR=ON -DTWOPHASE_SPH_ENABLE_TESTS=OFF \
    -DTWOPHASE_SPH_ENABLE_EXAMPLES=OFF -DTWOPHASE_SPH_ENABLE_BENCHMARKS=ON > "$out/configure.log" 2>&1 || { tail -40 "$out/configure.log"; exit 1; }
  cmake --build build/gpu -j"$(nproc)" --target ceilings_benchmark dam_break_3d_benchmark dam_break_3d_benchmark_batched \
    > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
  echo "== built in $(( $(date +%s) - start )) s"
  bin=build/gpu/benchmarks
fi
timeout 60 $bin/ceilings_benchmark --out "$out/ceilings.csv"
rm -f /tmp/thr_*.csv
exes=(dam_break_3d_benchmark dam_break_3d_benchmark_batched)
# any other build staged beside them as dam_break_3d_benchmark_<variant> runs too (rows suffixed _<variant>)
for f in $bin/dam_break_3d_benchmark_*; do
  v=$(basename "$f"); [ "$v" = dam_break_3d_benchmark_batched ] || exes+=("$v")
done
# physics first, then the builds: a short budget still compares every build on the base physics
for v in "base 0" "two_phase_full 0.1" "two_phase 0.1"; do set -- $v
  for exe in "${exes[@]}"; do
    [ "$(left)" -lt 120 ] && break 2
    suffix=${exe#dam_break_3d_benchmark}
    timeout 90 $bin/$exe --steps 20 --warmup 3 --physics $1 --sediment $2 --dx 0.006 --h-over-dx 1.3,2.0 \
      --out /tmp/thr_${exe}_$1.csv 2>&1 | grep -v "^wrote"
    [ -n "$suffix" ] && sed -i "2,\$ s/,$1,/,$1$suffix,/" /tmp/thr_${exe}_$1.csv
  done
done
{ head -1 -q /tmp/thr_*.csv | head -1; tail -q -n +2 /tmp/thr_*.csv; } > "$out/throughput.csv"
echo "== throughput done at $(( $(date +%s) - start )) s"
if command -v ncu >/dev/null && [ "$(left)" -gt 90 ]; then
  for ph in base two_phase_full; do
    timeout $(( $(left) / 2 )) ncu --csv --page details --kernel-name regex:"rates" --launch-skip 4 --launch-count 1 \
      --section SpeedOfLight --section Occupancy --section LaunchStats --section WarpStateStats \
      --section MemoryWorkloadAnalysis --section ComputeWorkloadAnalysis \
      $bin/dam_break_3d_benchmark --steps 2 --warmup 1 --physics $ph --sediment 0.1 --dx 0.01 --h-over-dx 1.3 \
      --out /tmp/ncu_bench.csv > "/tmp/ncu_$ph.csv" 2> "/tmp/ncu_$ph.err"
    echo "== ncu $ph rc=$? at $(( $(date +%s) - start )) s"
  done
  cat /tmp/ncu_*.csv > "$out/ncu_rates.csv"; tail -5 /tmp/ncu_*.err
fi
if [ -x $bin/accuracy_benchmark ] && [ "$(left)" -gt 60 ]; then
  # run time against error on the GPU, cheapest settings first (rows are written as they finish)
  timeout $(( $(left) - 30 )) $bin/accuracy_benchmark --cases poiseuille,dam_break,hydrostatic,settling \
    --resolutions 20,40 --h-over-dx 1.3,2.0 --precision float --out "$out/accuracy_gpu.csv" 2>&1 | tail -20
  echo "== accuracy rc=$? at $(( $(date +%s) - start )) s"
fi
python3 benchmarks/roofline/roofline.py --bench "$out/throughput.csv" --ceilings "$out/ceilings.csv" \
  --markdown "$out/roofline.md" 2>&1 | tail -20
echo "== done at $(( $(date +%s) - start )) s"
