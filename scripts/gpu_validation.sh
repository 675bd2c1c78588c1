#!/usr/bin/env bash
# The long validations on a GPU, in priority order, inside one time-boxed run:
#   scripts/gpu_validation.sh OUT_DIR [budget_s]          (with .deps from scripts/stage_deps.sh)
# 1. the two-phase settling column (CI label) and the 2D Poiseuille flow (CI label);
# 2. SPHERIC test 2 at dx 0.02 m against the Kleefsman et al. (2005) gauge heights;
# 2b. the decomposed-run tests with CUDA ranks (1 and 2 ranks sharing the one GPU);
# 3. the `full` label of the water-solver validations (hydrostatic 2D/3D 20 s, dam break,
#    Poiseuille) for the rest of the budget.
# Ninja builds the targets in parallel; ctest runs GPU_CTEST_J (default 3) tests at a time.
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}; budget=${2:-540}
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S . -B build/gpu "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DTWOPHASE_SPH_DEPS_DIR="$PWD/.deps" -DTWOPHASE_SPH_WERROR=ON -DTWOPHASE_SPH_ENABLE_TESTS=ON \
  -DTWOPHASE_SPH_ENABLE_EXAMPLES=ON -DTWOPHASE_SPH_ENABLE_BENCHMARKS=OFF > "$out/configure.log" 2>&1 || { tail -40 "$out/configure.log"; exit 1; }
# GPU_VALIDATION_STAGES=ci: only the two CI-label tests (when little GPU time is left)
stages=${GPU_VALIDATION_STAGES:-all}
targets=(validation_test_settling_column validation_test_poiseuille_2d)
[ "$stages" = all ] && targets+=(validation_test_hydrostatic validation_test_dam_break_2d spheric_test2_3d)
cmake --build build/gpu -j"$(nproc)" --target "${targets[@]}" > "$out/build.log" 2>&1 \
  || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
echo "== built in $(( $(date +%s) - start )) s"
if [ "$stages" = ci ]; then
  timeout $(( $(left) - 10 )) ctest --test-dir build/gpu -R "^validation_test_(settling_column|poiseuille_2d)$" -j2 \
    --output-on-failure > "$out/ctest_ci.log" 2>&1
  echo "== CI-label tests rc=$? at $(( $(date +%s) - start )) s"; grep -E "Test +#|tests passed|settling dx" "$out/ctest_ci.log"
  exit 0
fi

# 1 and 2 side by side (the example runs while the two tests share the GPU)
(timeout $(( $(left) - 20 )) build/gpu/examples/spheric_test2_3d --dx 0.02 --data tests/data/kleefsman_2005_heights.csv \
   --out "$out/spheric_dx002" > "$out/spheric.log" 2>&1; echo "== spheric rc=$? at $(( $(date +%s) - start )) s" >> "$out/spheric.log") &
timeout $(( $(left) - 20 )) ctest --test-dir build/gpu -R "^validation_test_(settling_column|poiseuille_2d)$" -j2 \
  --output-on-failure > "$out/ctest_ci.log" 2>&1
echo "== CI-label tests rc=$? at $(( $(date +%s) - start )) s"; grep -E "Test +#|tests passed" "$out/ctest_ci.log"
# decomposed runs with CUDA ranks (MPI): built after the tests above, so that a failure here costs nothing else
mpi_ok=0
(cmake --build build/gpu -j"$(nproc)" --target mpi_test_decomposed_runs > "$out/build_mpi.log" 2>&1 && echo built) | grep -q built \
  && mpi_ok=1 || { echo "== MPI test build failed or MPI absent:"; grep -E 'error|MPI' "$out/build_mpi.log" | head -20; }
if [ "$mpi_ok" = 1 ]; then
  timeout 120 ctest --test-dir build/gpu -R "^mpi_test_decomposed_runs_np(1|2)$" --output-on-failure > "$out/ctest_mpi.log" 2>&1
  echo "== MPI (CUDA ranks sharing the GPU) rc=$? at $(( $(date +%s) - start )) s"; grep -E "Test +#|tests passed|rank " "$out/ctest_mpi.log"
fi
tb=$(( $(left) - 15 ))
[ "$tb" -gt 30 ] && timeout $tb ctest --test-dir build/gpu -L full -R "hydrostatic|dam_break_2d|poiseuille_2d" \
  -j"${GPU_CTEST_J:-3}" --timeout $(( tb - 5 )) --output-on-failure > "$out/ctest_full.log" 2>&1
echo "== full-label tests at $(( $(date +%s) - start )) s"; grep -E "Test +#|tests passed" "$out/ctest_full.log" 2>/dev/null
wait
tail -15 "$out/spheric.log"
