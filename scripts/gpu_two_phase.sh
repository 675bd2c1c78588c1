#!/usr/bin/env bash
# GPU runs for the two-phase model, each time-boxed (a budget of seconds, under 10 minutes):
#   scripts/gpu_two_phase.sh OUT_DIR tests   CUDA build of the two-phase tests (+ the long single-
#                                            phase validations) and a ctest run of them
#   scripts/gpu_two_phase.sh OUT_DIR bench   CUDA build of the 3D benchmark and the two-phase
#                                            throughput table (h/dx 1.3 and 2.0, each closure)
#   scripts/gpu_two_phase.sh OUT_DIR all     both, with a shorter benchmark table
#   scripts/gpu_two_phase.sh OUT_DIR mini    three minutes: two-phase operator and backend-equality
#                                            tests, and the full two-phase model's throughput
#   scripts/gpu_two_phase.sh OUT_DIR quick   the two-phase throughput at h/dx 1.3 and 2.0 first (one
#                                            minute), then the CI-label validations of the water and
#                                            two-phase models for the rest of the budget
# Ninja builds every target of a mode at once (the Makefile generator builds several named
# targets one after another: 9 minutes instead of 1.5 for the test set). ctest runs GPU_CTEST_J
# tests at a time (default 3: processes sharing one GPU are time-sliced).
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}; mode=${2:-tests}; budget=${3:-560}
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S . -B build/gpu "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DTWOPHASE_SPH_DEPS_DIR="$PWD/.deps" -DTWOPHASE_SPH_WERROR=ON \
  -DTWOPHASE_SPH_ENABLE_TESTS=ON -DTWOPHASE_SPH_ENABLE_EXAMPLES=ON -DTWOPHASE_SPH_ENABLE_BENCHMARKS=ON \
  > "$out/configure.log" 2>&1 || { tail -40 "$out/configure.log"; exit 1; }
if [ "$mode" = quick ]; then
  targets="validation_test_dam_break_2d validation_test_hydrostatic validation_test_two_phase_backends \
validation_test_settled_bed validation_test_still_water_sediment validation_test_settling_column \
validation_test_sedimentation_column validation_test_restart dam_break_3d_benchmark"
  cmake --build build/gpu -j"$(nproc)" --target $targets > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
  echo "== built in $(( $(date +%s) - start )) s"
  b=build/gpu/benchmarks/dam_break_3d_benchmark
  for v in "base 0" "two_phase 0" "two_phase_full 0.1"; do set -- $v
    timeout 60 $b --steps 20 --warmup 3 --physics $1 --sediment $2 --dx 0.006 --h-over-dx 1.3,2.0 --out /tmp/tp_$1_$2.csv 2>&1 | grep -v "^wrote"
  done
  cat /tmp/tp_*.csv | sort -u > "$out/two_phase_gpu.csv"; echo "== bench done at $(( $(date +%s) - start )) s"
  tb=$(( $(left) - 10 ))
  timeout $tb ctest --test-dir build/gpu -R "validation_test_(dam_break_2d|hydrostatic|two_phase_backends|settled_bed|still_water_sediment|settling_column|sedimentation_column|restart)$" \
    -j"${GPU_CTEST_J:-3}" --timeout $(( tb - 5 )) --output-on-failure > "$out/ctest.log" 2>&1
  echo "== ctest rc=$? at $(( $(date +%s) - start )) s"; grep -E "Test +#|tests passed|Failed|\*\*\*" "$out/ctest.log" | head -40
  exit 0
fi
if [ "$mode" = mini ]; then
  cmake --build build/gpu -j"$(nproc)" --target validation_test_two_phase_backends operators_test_two_phase_operators \
    dam_break_3d_benchmark > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
  echo "== built in $(( $(date +%s) - start )) s"
  for t in validation_test_two_phase_backends operators_test_two_phase_operators; do
    timeout 60 build/gpu/tests/$t 2>&1 | tail -4 | tee -a "$out/ctest.log"; echo "== $t rc=${PIPESTATUS[0]}" | tee -a "$out/ctest.log"
  done
  b=build/gpu/benchmarks/dam_break_3d_benchmark
  for v in "base 0" "two_phase 0" "two_phase_full 0.1"; do set -- $v
    timeout $(( $(left) - 5 )) $b --steps 20 --warmup 3 --physics $1 --sediment $2 --dx 0.01 --h-over-dx 1.3,2.0 --out /tmp/tp_$1_$2.csv 2>&1 | grep -v "^wrote"
  done
  cat /tmp/tp_*.csv | sort -u > "$out/two_phase_gpu.csv"; echo "== mini done at $(( $(date +%s) - start )) s"
  exit 0
fi
if [ "$mode" = tests ] || [ "$mode" = all ]; then
  targets="validation_test_sedimentation_column validation_test_settled_bed validation_test_poiseuille_sediment \
validation_test_settling_column validation_test_still_water_sediment validation_test_two_phase_backends \
operators_test_two_phase_operators closures_test_settling_characteristics closures_test_hindered_settling \
closures_test_mixture_eos closures_test_sediment_pressure sand_dump_2d"
  [ "$mode" = tests ] && targets="$targets validation_test_hydrostatic validation_test_dam_break_2d"
  cmake --build build/gpu -j"$(nproc)" --target $targets > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
  echo "== built in $(( $(date +%s) - start )) s"
  [ "$mode" = all ] && targets="$targets dam_break_3d_benchmark"
  tb=$(( $(left) - 15 )); [ "$mode" = all ] && tb=$(( $(left) - ${GPU_BENCH_S:-150} ))
  timeout $tb ctest --test-dir build/gpu -E "_full$" -R "settling|still_water|two_phase|hindered|mixture_eos|sediment_pressure|sedimentation|settled_bed|poiseuille_sediment|validation_test_hydrostatic$|validation_test_dam_break_2d$|example_sand_dump" \
    -j8 --timeout $(( tb - 10 )) --output-on-failure > "$out/ctest.log" 2>&1
  echo "== ctest rc=$? at $(( $(date +%s) - start )) s"; grep -E "Test +#|tests passed|Failed|\*\*\*" "$out/ctest.log" | head -40
fi
if [ "$mode" = all ]; then
  b=build/gpu/benchmarks/dam_break_3d_benchmark
  run() { timeout $(( $(left) - 5 )) $b --steps 20 --warmup 3 "$@" 2>&1 | grep -v "^wrote" ; }
  run --physics base --dx 0.006 --h-over-dx 1.3,2.0 --out /tmp/tp_base.csv
  run --physics two_phase --dx 0.006 --h-over-dx 1.3,2.0 --out /tmp/tp_two_phase_water.csv
  run --physics two_phase_full --sediment 0.1 --dx 0.006 --h-over-dx 1.3,2.0 --out /tmp/tp_two_phase_full_sed.csv
  if [ "${GPU_SHORT:-0}" != 1 ]; then
    run --physics two_phase --sediment 0.1 --dx 0.006 --h-over-dx 1.3,2.0 --out /tmp/tp_two_phase_sed.csv
    run --physics two_phase_no_filter --sediment 0.1 --dx 0.006 --h-over-dx 1.3 --out /tmp/tp_two_phase_no_filter_sed.csv
    run --physics two_phase_contact --sediment 0.1 --dx 0.006 --h-over-dx 1.3 --out /tmp/tp_two_phase_contact_sed.csv
    run --physics two_phase_sps --sediment 0.1 --dx 0.006 --h-over-dx 1.3 --out /tmp/tp_two_phase_sps_sed.csv
  fi
  echo "== bench done at $(( $(date +%s) - start )) s"
  cat /tmp/tp_*.csv | sort -u > "$out/two_phase_gpu.csv"
elif [ "$mode" = bench ]; then
  cmake --build build/gpu -j"$(nproc)" --target dam_break_3d_benchmark > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
  echo "== built in $(( $(date +%s) - start )) s"
  b=build/gpu/benchmarks/dam_break_3d_benchmark
  run() { timeout $(( $(left) - 5 )) $b --steps 30 --warmup 5 "$@" 2>&1 | grep -v "^wrote" ; }
  run --physics base --dx 0.01,0.006 --h-over-dx 1.3,2.0 --out "/tmp/tp_base.csv"
  run --physics two_phase --dx 0.01,0.006 --h-over-dx 1.3,2.0 --out "/tmp/tp_two_phase_water.csv"
  for ph in two_phase two_phase_no_filter two_phase_contact two_phase_sps two_phase_full; do
    run --physics $ph --sediment 0.1 --dx 0.006 --h-over-dx 1.3,2.0 --out "/tmp/tp_${ph}_sed.csv"
  done
  run --physics two_phase --sediment 0.1 --dx 0.004 --h-over-dx 1.3 --out "/tmp/tp_two_phase_large.csv"
  echo "== bench done at $(( $(date +%s) - start )) s"
  cat /tmp/tp_*.csv | sort -u > "$out/two_phase_gpu.csv"
fi
