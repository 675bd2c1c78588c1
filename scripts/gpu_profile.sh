#!/usr/bin/env bash
# GPU performance runs: ceilings, the builds of the neighbour loop against each
# other, an Nsight Compute profile of the rates kernels, the scaling with N and the accuracy sweep.
#   scripts/gpu_profile.sh OUT_DIR [budget_s] [parts]  (with .deps, staged by scripts/stage_deps.sh,
#                                                   or .gpubin from scripts/gpu_prebuild.sh: no compiling)
# parts: a comma list of throughput, ncu, scaling, accuracy (default throughput,ncu,accuracy), so
# that two runs can share the work when one run's time limit does not hold it all; the variable
# PROFILE_PHYSICS narrows the throughput part to some physics (see below).
# Writes into OUT_DIR: gpu.txt, ceilings.csv, throughput.csv (dam_break_3d_benchmark rows, column
# physics suffixed _batched for the DAM_BREAK_3D_NEIGHBOUR_BATCH=8 build, tps::neighbour_visits<8>), ncu_rates.csv (one
# rates launch of base and two_phase_full, and of base with 2 cells per support: speed of light, occupancy, launch statistics, warp states) and
# roofline.md (benchmarks/roofline/roofline.py on the two CSVs, when python3 is there), and
# accuracy_gpu.csv (accuracy_benchmark, float, when staged and time is left), scaling_gpu.csv
# (scaling_benchmark, 3D and 2D, single_phase and two_phase_full, N from 10^4 up).
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}; budget=${2:-540}; parts=,${3:-throughput,ncu,accuracy},
want() { [[ $parts == *",$1,"* ]]; }
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
mkdir -p "$out"
export TWOPHASE_SPH_TEST_DATA="$PWD/tests/data"  # the accuracy benchmark reads the dam-break data there
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
if [ -x .gpubin/ceilings_benchmark ] && [ -x .gpubin/dam_break_3d_benchmark ] && [ -x .gpubin/dam_break_3d_benchmark_batched ]; then
  bin=.gpubin  # staged by scripts/gpu_prebuild.sh (copied along): nothing to compile here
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
if want throughput; then
rm -f /tmp/thr_*.csv
exes=(dam_break_3d_benchmark dam_break_3d_benchmark_batched)
# any other build staged beside them as dam_break_3d_benchmark_<variant> runs too (rows suffixed _<variant>)
for f in $bin/dam_break_3d_benchmark_*; do
  v=$(basename "$f"); [ "$v" = dam_break_3d_benchmark_batched ] || exes+=("$v")
done
# physics first, then the builds: a short budget still compares every build on the base physics
# PROFILE_PHYSICS (a ;-list of "physics sediment") picks the physics, e.g. PROFILE_PHYSICS="base 0";
# PROFILE_STEPS the timed steps of each run (default 20)
IFS=';' read -r -a physics_list <<< "${PROFILE_PHYSICS:-base 0;two_phase_full 0.1;two_phase 0.1}"
for v in "${physics_list[@]}"; do set -- $v
  for exe in "${exes[@]}"; do
    [ "$(left)" -lt 120 ] && break 2
    suffix=${exe#dam_break_3d_benchmark}
    # builds that know cells per support radius run 1 and 2 (column cells_per_support); older staged ones run as built
    cps=(); grep -q -a -- "--cells-per-support" $bin/$exe && cps=(--cells-per-support 1,2)
    timeout 150 $bin/$exe --steps ${PROFILE_STEPS:-20} --warmup 3 --physics $1 --sediment $2 --dx 0.006 --h-over-dx 1.3,2.0 "${cps[@]}" \
      --out /tmp/thr_${exe}_$1.csv 2>&1 | grep -v "^wrote"
    [ -n "$suffix" ] && sed -i "2,\$ s/,$1,/,$1$suffix,/" /tmp/thr_${exe}_$1.csv
  done
done
{ head -1 -q /tmp/thr_*.csv | head -1; tail -q -n +2 /tmp/thr_*.csv; } > "$out/throughput.csv"
echo "== throughput done at $(( $(date +%s) - start )) s"
fi
if want ncu && command -v ncu >/dev/null && [ "$(left)" -gt 90 ]; then
  for run in "base 1" "two_phase_full 1" "base 2"; do set -- $run; ph=$1
    [ "$(left)" -lt 90 ] && break
    cps=(); grep -q -a -- "--cells-per-support" $bin/dam_break_3d_benchmark && cps=(--cells-per-support $2)
    [ "$2" = 2 ] && [ ${#cps[@]} = 0 ] && break
    # match the mangled name: the kernel's plain function name is cub's static_kernel or our
    # pass_kernel, and only its template arguments name the rates functor
    timeout $(( $(left) / 2 )) ncu --csv --page details --kernel-name-base mangled --kernel-name regex:"rates" \
      --launch-skip 4 --launch-count 1 --clock-control none \
      --section SpeedOfLight --section Occupancy --section LaunchStats --section WarpStateStats \
      --section MemoryWorkloadAnalysis --section ComputeWorkloadAnalysis --section InstructionStats \
      $bin/dam_break_3d_benchmark --steps 2 --warmup 1 --physics $ph --sediment 0.1 --dx 0.01 --h-over-dx 1.3 "${cps[@]}" \
      --out /tmp/ncu_bench.csv > "/tmp/ncu_${ph}_cps$2.csv" 2> "/tmp/ncu_${ph}_cps$2.err"
    echo "== ncu $ph, cells per support $2: rc=$? at $(( $(date +%s) - start )) s"
  done
  for f in /tmp/ncu_*.csv; do echo "# $(basename $f .csv)"; cat "$f"; done > "$out/ncu_rates.csv"; tail -5 /tmp/ncu_*.err
fi
if want scaling && [ -x $bin/scaling_benchmark ] && [ "$(left)" -gt 60 ]; then
  # time per step against N up to 3 × 10^7 particles (about 4 GB of the card at ~120 B each:
  # the scenes are built on the host, which bounds N here, not the card's memory)
  timeout $(( $(left) - 20 )) $bin/scaling_benchmark --dim 3,2 --physics single_phase,two_phase_full \
    --n-target 1e4,1e5,1e6,4e6,1.6e7,3e7 --steps 10 --warmup 3 --out "$out/scaling_gpu.csv" 2>&1 | tail -30
  echo "== scaling rc=$? at $(( $(date +%s) - start )) s"
fi
if want accuracy && [ -x $bin/accuracy_benchmark ] && [ "$(left)" -gt 60 ]; then
  # run time against error on the GPU, cheapest settings first (rows are written as they finish)
  timeout $(( $(left) - 30 )) $bin/accuracy_benchmark --cases poiseuille,dam_break,hydrostatic,settling \
    --resolutions 20,40 --h-over-dx 1.3,2.0 --precision float --out "$out/accuracy_gpu.csv" 2>&1 | tail -20
  echo "== accuracy rc=$? at $(( $(date +%s) - start )) s"
fi
[ -f "$out/throughput.csv" ] && python3 benchmarks/roofline/roofline.py --bench "$out/throughput.csv" --ceilings "$out/ceilings.csv" \
  --markdown "$out/roofline.md" 2>&1 | tail -20
echo "== done at $(( $(date +%s) - start )) s"
