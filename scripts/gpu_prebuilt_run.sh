#!/usr/bin/env bash
# Runs, on the GPU machine, the binaries `scripts/gpu_prebuild.sh validation` staged in .gpubin (copy it along):
#   bash scripts/gpu_prebuilt_run.sh OUT_DIR [budget_s]
# In priority order, each under a time limit, logs written as they go (a cut-off call still
# brings back what finished):
#   0. the quick GPU correctness tests: neighbour search, cells per support, backend equality;
#   1. the decomposed-run tests with CUDA ranks (1 and 2 ranks sharing the GPU), when mpiexec is there;
#   2. the CI-label settling column and Poiseuille 2D tests, side by side, with SPHERIC test 2 at
#      dx 0.02 m against the Kleefsman et al. (2005) gauges in the background;
#   3. the `full` label of hydrostatic, 2D dam break and Poiseuille for the rest of the budget.
# If a binary cannot start (a library missing on that machine) it says so, and
# scripts/gpu_validation.sh (which builds there) is the fallback.
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/gpu-out}; budget=${2:-500}
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
cat .gpubin/commit.txt | tee -a "$out/gpu.txt"
missing=$(for f in .gpubin/*; do [ -x "$f" ] && ldd "$f" | grep "not found"; done | sort -u)
[ -n "$missing" ] && { echo "== libraries missing here:"; echo "$missing"; }
export OMP_NUM_THREADS=1 TWOPHASE_SPH_TEST_DATA="$PWD/tests/data"
b=.gpubin
line="stdbuf -oL -eL"   # line-buffered logs: a cut-off run keeps what it printed
[ -x $b/validation_test_settling_column ] || { echo "no validation set in .gpubin: run scripts/gpu_prebuild.sh validation here"; exit 1; }
# 0: the neighbour search against brute force, 1 against 2 cells per support radius, and the CUDA
#    backend against the host system (single phase and two-phase): quick, and every later figure rests on them
for t in neighbours_test_cell_list validation_test_cells_per_support validation_test_restart validation_test_two_phase_backends; do
  [ -x $b/$t ] || continue
  timeout 120 $line $b/$t > "$out/quick_$t.log" 2>&1
  echo "== $t rc=$? at $(( $(date +%s) - start )) s" | tee -a "$out/quick_$t.log"
  grep -E "passed|failed" "$out/quick_$t.log" | tail -1
done
# 1: the decomposed runs with CUDA ranks first (that path has never run on a GPU)
if command -v mpiexec >/dev/null && [ "$(left)" -gt 150 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
  for np in 1 2; do
    timeout 90 mpiexec --oversubscribe -np $np -x OMP_NUM_THREADS -x TWOPHASE_SPH_TEST_DATA -x OMPI_MCA_btl_vader_single_copy_mechanism $b/mpi_test_decomposed_runs \
      > "$out/mpi_np$np.log" 2>&1
    echo "== MPI CUDA ranks np$np rc=$? at $(( $(date +%s) - start )) s" | tee -a "$out/mpi_np$np.log"
    grep -E "passed|failed" "$out/mpi_np$np.log" | tail -2
  done
fi
# 2
(timeout $(( $(left) - 20 )) stdbuf -oL $b/spheric_test2_3d --dx 0.02 --data tests/data/kleefsman_2005_heights.csv \
   --out "$out/spheric_dx002" > "$out/spheric.log" 2>&1; echo "== spheric rc=$? at $(( $(date +%s) - start )) s" >> "$out/spheric.log") &
(timeout $(( $(left) - 20 )) $line $b/validation_test_poiseuille_2d "~[full]" -d yes > "$out/poiseuille_ci.log" 2>&1;
 echo "== rc=$? at $(( $(date +%s) - start )) s" >> "$out/poiseuille_ci.log") &
poiseuille=$!
timeout $(( $(left) - 20 )) $line $b/validation_test_settling_column "~[full]" -d yes > "$out/settling_ci.log" 2>&1
echo "== rc=$? at $(( $(date +%s) - start )) s" >> "$out/settling_ci.log"
wait $poiseuille
for f in settling_ci poiseuille_ci; do echo "-- $f:"; grep -E "passed|failed|FAILED|== rc|settling dx" "$out/$f.log" | tail -6; done
# 3
for t in poiseuille_2d hydrostatic dam_break_2d; do
  tb=$(( $(left) - 15 ))
  [ "$tb" -lt 30 ] && break
  timeout $tb $line $b/validation_test_$t "[full]" -d yes > "$out/${t}_full.log" 2>&1
  echo "== $t full rc=$? at $(( $(date +%s) - start )) s" | tee -a "$out/${t}_full.log"
done
wait
tail -12 "$out/spheric.log"
