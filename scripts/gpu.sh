#!/usr/bin/env bash
# Everything run on or for the GPU machine (CUDA backend, sm_90), one stage per call:
#
#   scripts/gpu.sh prebuild [validation|profile]   HERE (no GPU needed): CUDA binaries into .gpubin/,
#                                                  packed as .gpubin_pack/<set>.tar.gz
#   scripts/gpu.sh test OUT [budget_s]             build everything, run every test (`full` included)
#   scripts/gpu.sh quick OUT [exe[:file] ...]      build and run a few test executables, then the
#                                                  neighbour benchmark (when GPU time is short)
#   scripts/gpu.sh all OUT [budget_s]              build everything, every non-`full` test, then the
#                                                  neighbour and 3D dam-break benchmarks
#   scripts/gpu.sh validation OUT [budget_s]       the owed validations in priority order (prebuilt
#                                                  binaries from .gpubin when staged, else built there)
#   scripts/gpu.sh two-phase OUT MODE [budget_s]   two-phase tests/throughput; MODE tests|bench|all|mini|quick
#   scripts/gpu.sh profile OUT [budget_s] [parts]  ceilings, A/B throughput, Nsight Compute, scaling, accuracy
#   scripts/gpu.sh scaling OUT [budget_s]          time per step against N up to 3e7 (3D) / 1e8 (2D), resumable
#
# The GPU machine has nvcc and CMake but no package registry: stage the headers first with
# scripts/stage_deps.sh (-> .deps/) and copy .deps along; or prebuild here and copy .gpubin_pack along:
#   there: mkdir -p .gpubin && tar -C .gpubin -xzf .gpubin_pack/<set>.tar.gz && bash scripts/gpu.sh validation OUT 500
# Builds use the CMake presets cuda-sm90 (build/gpu) and cuda-sm90-variants (build/gpu-prebuilt, with
# the A/B variants of the 3D benchmark). Every stage is time-boxed by its budget (default 540 s,
# counted from the start), writes its logs into OUT as it goes (a cut-off call keeps what finished)
# and records the card in OUT/gpu.txt. Stage details are in the comment above each stage below.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/local/cuda/bin:$PATH
[ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null && export CMAKE_GENERATOR=Ninja  # parallel named targets

usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 2; }
stage=${1:-}; shift || true
start=$(date +%s)
budget=540
left() { echo $(( budget - ($(date +%s) - start) )); }
since() { echo $(( $(date +%s) - start )); }
line="stdbuf -oL -eL"   # line-buffered logs: a cut-off run keeps what it printed

gpu_info() {  # the card, into OUT/gpu.txt
  mkdir -p "$out"
  nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv,noheader | tee "$out/gpu.txt"
}
configure() {  # configure <preset>: into build/gpu (cuda-sm90) or build/gpu-prebuilt (cuda-sm90-variants)
  cmake --preset "$1" > "$out/configure.log" 2>&1 || { tail -40 "$out/configure.log"; exit 1; }
}
build() {  # build <preset> [targets...]: everything without targets
  local preset=$1; shift
  local t=(); [ $# -gt 0 ] && t=(--target "$@")
  cmake --build --preset "$preset" -j"$(nproc)" "${t[@]}" > "$out/build.log" 2>&1 \
    || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
  echo "== built in $(since) s"
}
# run_case <log> <timeout_s> <binary> <test file> [more of the Catch2 spec]: one test source of a
# group executable (tests/CMakeLists.txt), e.g. run_case x.log 120 .gpubin/validation_water test_restart
run_case() {
  local log=$1 limit=$2 bin=$3 file=$4 extra=${5:-}
  timeout "$limit" $line "$bin" -# -w NoTests "[#$file]$extra" -d yes > "$log" 2>&1
}

# ---------------------------------------------------------------------------------------------
# prebuild [validation|profile]: builds, on this (GPU-less) machine, CUDA binaries still owed a GPU
# run and stages them in .gpubin/ (git-ignored through .git/info/exclude), so that the GPU machine
# spends its time running rather than compiling. Each set is also packed as
# .gpubin_pack/<set>.tar.gz (gzip takes a set to about a third), which is small enough to copy
# along with the tree. Use the same CUDA 13 toolkit and sm_90 as
# the GPU machine; the CUDA runtime is linked statically. The binaries need the device's own
# libhdf5_serial.so.103 and libmpi.so.40 (same sonames on Debian 12 and Ubuntu 24.04); the
# validation stage checks with ldd and says what is missing.
#   validation: then `bash scripts/gpu.sh validation $OUT 500` there
#   profile:    then `bash scripts/gpu.sh profile $OUT 500` there
stage_prebuild() {
  local set_name=${1:-validation} targets
  case "$set_name" in
    validation) targets=(unit_foundation validation_water validation_two_phase spheric_test2_3d mpi_tests) ;;
    profile) targets=(ceilings_benchmark dam_break_3d_benchmark dam_break_3d_benchmark_batched dam_break_3d_benchmark_lb3
                      dam_break_3d_benchmark_fastmath accuracy_benchmark scaling_benchmark) ;;
    *) echo "gpu.sh prebuild: unknown set '$set_name' (validation or profile)" >&2; exit 2 ;;
  esac
  out=build/gpu-prebuilt-logs; mkdir -p "$out"
  set -e
  configure cuda-sm90-variants
  build cuda-sm90-variants "${targets[@]}"
  for d in /.gpubin/ /.gpubin_pack/; do grep -qx "$d" .git/info/exclude 2>/dev/null || echo "$d" >> .git/info/exclude; done
  rm -rf .gpubin && mkdir -p .gpubin
  for t in "${targets[@]}"; do
    f=$(find build/gpu-prebuilt -type f -name "$t" -perm -u+x | head -1)
    [ -n "$f" ] || { echo "gpu.sh prebuild: $t was not built" >&2; exit 1; }
    cp "$f" .gpubin/
  done
  { git rev-parse HEAD; echo "set: $set_name"; } > .gpubin/commit.txt
  git diff --quiet HEAD -- include tests examples benchmarks reference || echo "(with uncommitted changes)" >> .gpubin/commit.txt
  local tree_mb bin_mb pack_mb
  tree_mb=$(( $(git ls-files -z | xargs -0 du -cb 2>/dev/null | tail -1 | cut -f1) / 1048576 ))
  bin_mb=$(( $(du -sb .gpubin | cut -f1) / 1048576 ))
  echo "gpu.sh prebuild: staged the $set_name set (${#targets[@]} binaries of $(head -1 .gpubin/commit.txt)) in .gpubin: $bin_mb MiB + $tree_mb MiB of tree"
  mkdir -p .gpubin_pack && tar -C .gpubin -czf ".gpubin_pack/$set_name.tar.gz" .
  pack_mb=$(( $(du -cb .gpubin_pack/*.tar.gz | tail -1 | cut -f1) / 1048576 ))
  echo "gpu.sh prebuild: packed .gpubin_pack/$set_name.tar.gz; every pack there: $pack_mb MiB"
  [ $(( pack_mb + tree_mb )) -lt 62 ] || echo "gpu.sh prebuild: WARNING: the packs and the tree are over 62 MiB; remove a pack" >&2
}

# ---------------------------------------------------------------------------------------------
# test OUT [budget_s]: CUDA build of everything and ctest of every test, the `full` label included
# (GPU_CTEST_J tests at a time, default 4).
stage_test() {
  out=${1:-build/gpu-out}; budget=${2:-540}
  gpu_info; configure cuda-sm90; build cuda-sm90
  timeout $(( $(left) - 10 )) ctest --test-dir build/gpu -j"${GPU_CTEST_J:-4}" --timeout $(( $(left) - 15 )) \
    --output-on-failure > "$out/ctest.log" 2>&1
  echo "== ctest rc=$? at $(since) s"; grep -E "Test +#|tests passed|Failed|\*\*\*" "$out/ctest.log" | tail -60
}

# ---------------------------------------------------------------------------------------------
# quick OUT [executable[:test file] ...]: a short check when GPU time is short: builds the named
# test executables (tests/CMakeLists.txt groups) and the neighbour benchmark, runs each (only the
# named test file's cases when given; never the `full` label), then the benchmark at a few sizes.
# Default: unit_foundation:test_particle_set unit_foundation:test_cell_list
# unit_foundation:test_wendland_c2 validation_water:test_restart validation_water:test_dam_break_2d.
stage_quick() {
  out=${1:-build/gpu-out}; shift || true; budget=${GPU_QUICK_BUDGET:-540}
  local cases=("$@")
  [ ${#cases[@]} -gt 0 ] || cases=(unit_foundation:test_particle_set unit_foundation:test_cell_list
                                    unit_foundation:test_wendland_c2 validation_water:test_restart validation_water:test_dam_break_2d)
  local exes; exes=$(printf '%s\n' "${cases[@]}" | sed 's/:.*//' | sort -u)
  gpu_info; configure cuda-sm90; build cuda-sm90 $exes neighbour_benchmark
  local c
  for c in "${cases[@]}"; do
    if [[ $c == *:* ]]; then run_case /tmp/quick.log 300 build/gpu/tests/${c%%:*} ${c#*:} "~[full]"
    else timeout 300 build/gpu/tests/$c "~[full]" > /tmp/quick.log 2>&1; fi
    echo "== $c rc=$?" >> /tmp/quick.log; tail -4 /tmp/quick.log | tee -a "$out/tests.log"
  done
  build/gpu/benchmarks/neighbour_benchmark --sizes 10000,100000,1000000,10000000 --repeats 3 --out "$out/neighbours_gpu.csv" 2>&1 | tail -34
}

# ---------------------------------------------------------------------------------------------
# all OUT [budget_s]: one call on the GPU machine that does everything a GPU run needs: CUDA build of
# tests, examples and benchmarks; every non-`full` test; the neighbour benchmark up to 10^7
# particles; the 3D dam-break throughput up to tens of millions of particles (GPU_DAM_DX, default
# 0.02,0.01,0.006,0.004,0.003). GPU_SKIP_BENCH=1 stops after the tests.
stage_all() {
  out=${1:-build/gpu-out}; budget=${2:-570}
  gpu_info; configure cuda-sm90; build cuda-sm90
  timeout $(( $(left) - 200 )) ctest --preset cuda-sm90 -j4 --timeout 200 > "$out/ctest.log" 2>&1
  echo "== ctest rc=$? at $(since) s"; grep -E "tests passed|Failed|\*\*\*" "$out/ctest.log" | head -20
  [ "${GPU_SKIP_BENCH:-0}" = 1 ] && return 0
  timeout $(( $(left) / 3 )) build/gpu/benchmarks/neighbour_benchmark --sizes 100000,1000000,10000000 --dims 2,3 --repeats 5 \
    --out "$out/neighbours_gpu.csv" > "$out/neighbours.log" 2>&1; echo "== neighbours rc=$? at $(since) s"
  timeout $(( $(left) - 10 )) build/gpu/benchmarks/dam_break_3d_benchmark --dx "${GPU_DAM_DX:-0.02,0.01,0.006,0.004,0.003}" \
    --h-over-dx 1.3 --steps 50 --warmup 5 --out "$out/dam_break_3d_gpu.csv" > "$out/dam_break.log" 2>&1
  echo "== dam break rc=$? at $(since) s"
  cat "$out/neighbours_gpu.csv" "$out/dam_break_3d_gpu.csv" 2>/dev/null
}

# ---------------------------------------------------------------------------------------------
# validation OUT [budget_s]: the validations owed a GPU pass, in priority order, each under a time
# limit. With .gpubin staged by `prebuild validation` nothing is compiled; otherwise the needed
# targets are built there (with .deps copied along).
#   0. the quick GPU correctness tests: neighbour search against brute force, 1 against 2 cells per
#      support radius, restart, CUDA against the host backend (single phase and two-phase);
#   1. the decomposed-run tests with CUDA ranks (1 and 2 ranks sharing the GPU), when mpiexec is there;
#   2. the CI-label settling column and Poiseuille 2D tests, side by side, with SPHERIC test 2 at
#      dx 0.02 m against the Kleefsman et al. (2005) gauges in the background;
#   3. the `full` label of Poiseuille 2D, hydrostatic and 2D dam break for the rest of the budget.
# GPU_VALIDATION_STAGES=ci: only step 2's two tests (when little GPU time is left).
stage_validation() {
  out=${1:-build/gpu-out}; budget=${2:-540}
  gpu_info
  local b
  if [ -x .gpubin/validation_two_phase ]; then
    b=.gpubin; cat .gpubin/commit.txt | tee -a "$out/gpu.txt"
    local missing; missing=$(for f in .gpubin/*; do [ -x "$f" ] && ldd "$f" | grep "not found"; done | sort -u)
    [ -n "$missing" ] && { echo "== libraries missing here (build there instead: remove .gpubin):"; echo "$missing"; }
  else
    configure cuda-sm90
    build cuda-sm90 unit_foundation validation_water validation_two_phase spheric_test2_3d
    b=build/gpu/bin; mkdir -p $b
    for t in unit_foundation validation_water validation_two_phase; do ln -sf "$PWD/build/gpu/tests/$t" $b/; done
    ln -sf "$PWD/build/gpu/examples/spheric_test2_3d" $b/
    # the MPI tests: built after the rest, so that a failure here costs nothing else
    cmake --build --preset cuda-sm90 -j"$(nproc)" --target mpi_tests > "$out/build_mpi.log" 2>&1 \
      && ln -sf "$PWD/build/gpu/tests/mpi_tests" $b/ || { echo "== MPI test build failed or MPI absent:"; grep -E 'error|MPI' "$out/build_mpi.log" | head -20; }
  fi
  export OMP_NUM_THREADS=1 TWOPHASE_SPH_TEST_DATA="$PWD/tests/data"
  local stages=${GPU_VALIDATION_STAGES:-all}
  if [ "$stages" = all ]; then
    # 0: quick, and every later figure rests on them
    for c in "unit_foundation test_cell_list" "validation_water test_cells_per_support" "validation_water test_restart" \
             "validation_two_phase test_two_phase_backends"; do set -- $c
      run_case "$out/quick_$2.log" 120 $b/$1 $2
      echo "== $2 rc=$? at $(since) s" | tee -a "$out/quick_$2.log"; grep -E "passed|failed" "$out/quick_$2.log" | tail -1
    done
    # 1: the decomposed runs with CUDA ranks
    if [ -x $b/mpi_tests ] && command -v mpiexec >/dev/null && [ "$(left)" -gt 150 ]; then
      export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
      for np in 1 2; do
        timeout 90 mpiexec --oversubscribe -np $np -x OMP_NUM_THREADS -x TWOPHASE_SPH_TEST_DATA -x OMPI_MCA_btl_vader_single_copy_mechanism \
          $b/mpi_tests -# -w NoTests "[#test_decomposed_runs]" > "$out/mpi_np$np.log" 2>&1
        echo "== MPI CUDA ranks np$np rc=$? at $(since) s" | tee -a "$out/mpi_np$np.log"; grep -E "passed|failed" "$out/mpi_np$np.log" | tail -2
      done
    fi
    (timeout $(( $(left) - 20 )) stdbuf -oL $b/spheric_test2_3d --dx 0.02 --data tests/data/kleefsman_2005_heights.csv \
       --out "$out/spheric_dx002" > "$out/spheric.log" 2>&1; echo "== spheric rc=$? at $(since) s" >> "$out/spheric.log") &
  fi
  # 2
  (run_case "$out/poiseuille_ci.log" $(( $(left) - 20 )) $b/validation_water test_poiseuille_2d "~[full]"
   echo "== rc=$? at $(since) s" >> "$out/poiseuille_ci.log") &
  local poiseuille=$!
  run_case "$out/settling_ci.log" $(( $(left) - 20 )) $b/validation_two_phase test_settling_column "~[full]"
  echo "== rc=$? at $(since) s" >> "$out/settling_ci.log"
  wait $poiseuille
  for f in settling_ci poiseuille_ci; do echo "-- $f:"; grep -E "passed|failed|FAILED|== rc|settling dx" "$out/$f.log" | tail -6; done
  [ "$stages" = all ] || return 0
  # 3
  for c in "validation_water test_poiseuille_2d" "validation_water test_hydrostatic" "validation_water test_dam_break_2d"; do set -- $c
    local tb=$(( $(left) - 15 ))
    [ "$tb" -lt 30 ] && break
    run_case "$out/${2#test_}_full.log" $tb $b/$1 $2 "[full]"
    echo "== ${2#test_} full rc=$? at $(since) s" | tee -a "$out/${2#test_}_full.log"
  done
  wait
  tail -12 "$out/spheric.log"
}

# ---------------------------------------------------------------------------------------------
# two-phase OUT MODE [budget_s], time-boxed to its budget (default under 10 minutes):
#   tests  CUDA build of the two-phase tests (+ the long single-phase validations) and a ctest run
#   bench  CUDA build of the 3D benchmark and the two-phase throughput table (h/dx 1.3 and 2.0, each closure)
#   all    both, with a shorter benchmark table (GPU_BENCH_S: seconds kept for it, default 150;
#          GPU_SHORT=1: base, water and full model only)
#   mini   three minutes: two-phase operator and backend-equality tests, and the full model's throughput
#   quick  the two-phase throughput at h/dx 1.3 and 2.0 first (one minute), then the CI-label
#          validations of the water and two-phase models for the rest of the budget
# ctest runs GPU_CTEST_J tests at a time (default 3: processes sharing one GPU are time-sliced).
stage_two_phase() {
  out=${1:-build/gpu-out}; local mode=${2:-tests}; budget=${3:-560}
  gpu_info; configure cuda-sm90
  local b=build/gpu/benchmarks/dam_break_3d_benchmark
  throughput() {  # throughput <dx> <steps> <"physics sediment" ...>
    local dx=$1 steps=$2; shift 2
    for v in "$@"; do set -- $v
      local limit=$(( $(left) - 5 )); [ -n "${tp_cap:-}" ] && [ "$limit" -gt "$tp_cap" ] && limit=$tp_cap
      timeout "$limit" $b --steps "$steps" --warmup "${tp_warmup:-3}" --physics $1 --sediment $2 --dx "$dx" \
        --h-over-dx 1.3,2.0 --out /tmp/tp_$1_$2.csv 2>&1 | grep -v "^wrote"
    done
    cat /tmp/tp_*.csv | sort -u > "$out/two_phase_gpu.csv"; echo "== throughput done at $(since) s"
  }
  rm -f /tmp/tp_*.csv
  case "$mode" in
    quick)
      build cuda-sm90 validation_water validation_two_phase dam_break_3d_benchmark
      tp_cap=60 throughput 0.006 20 "base 0" "two_phase 0" "two_phase_full 0.1"
      local tb=$(( $(left) - 10 ))
      timeout $tb ctest --test-dir build/gpu -R "validation_test_(dam_break_2d|hydrostatic|two_phase_backends|settled_bed|still_water_sediment|settling_column|sedimentation_column|restart)$" \
        -j"${GPU_CTEST_J:-3}" --timeout $(( tb - 5 )) --output-on-failure > "$out/ctest.log" 2>&1
      echo "== ctest rc=$? at $(since) s"; grep -E "Test +#|tests passed|Failed|\*\*\*" "$out/ctest.log" | head -40 ;;
    mini)
      build cuda-sm90 validation_two_phase unit_physics dam_break_3d_benchmark
      for c in "validation_two_phase test_two_phase_backends" "unit_physics test_two_phase_operators"; do set -- $c
        run_case /tmp/mini.log 60 build/gpu/tests/$1 $2; echo "== $2 rc=$?" >> /tmp/mini.log; tail -5 /tmp/mini.log | tee -a "$out/ctest.log"
      done
      throughput 0.01 20 "base 0" "two_phase 0" "two_phase_full 0.1" ;;
    tests|all)
      build cuda-sm90 validation_two_phase validation_water unit_physics sand_dump_2d
      local tb=$(( $(left) - 15 )); [ "$mode" = all ] && tb=$(( $(left) - ${GPU_BENCH_S:-150} ))
      local re="settling|still_water|two_phase|hindered|mixture_eos|sediment_pressure|sedimentation|settled_bed|poiseuille_sediment|example_sand_dump"
      [ "$mode" = tests ] && re="$re|validation_test_hydrostatic$|validation_test_dam_break_2d$"
      timeout $tb ctest --test-dir build/gpu -E "_full$" -R "$re" -j8 --timeout $(( tb - 10 )) --output-on-failure > "$out/ctest.log" 2>&1
      echo "== ctest rc=$? at $(since) s"; grep -E "Test +#|tests passed|Failed|\*\*\*" "$out/ctest.log" | head -40
      if [ "$mode" = all ]; then
        build cuda-sm90 dam_break_3d_benchmark
        throughput 0.006 20 "base 0" "two_phase 0" "two_phase_full 0.1"
        [ "${GPU_SHORT:-0}" = 1 ] || throughput 0.006 20 "two_phase 0.1" "two_phase_no_filter 0.1" "two_phase_contact 0.1" "two_phase_sps 0.1"
      fi ;;
    bench)
      build cuda-sm90 dam_break_3d_benchmark
      tp_warmup=5 throughput 0.01,0.006 30 "base 0" "two_phase 0"
      tp_warmup=5 throughput 0.006 30 "two_phase 0.1" "two_phase_no_filter 0.1" "two_phase_contact 0.1" "two_phase_sps 0.1" "two_phase_full 0.1"
      timeout $(( $(left) - 5 )) $b --steps 30 --warmup 5 --physics two_phase --sediment 0.1 --dx 0.004 --h-over-dx 1.3 \
        --out /tmp/tp_two_phase_large.csv 2>&1 | grep -v "^wrote"
      cat /tmp/tp_*.csv | sort -u > "$out/two_phase_gpu.csv" ;;
    *) echo "gpu.sh two-phase: unknown mode '$mode' (tests, bench, all, mini or quick)" >&2; exit 2 ;;
  esac
}

# ---------------------------------------------------------------------------------------------
# profile OUT [budget_s] [parts]: the performance measurements (with .deps, or .gpubin from
# `prebuild profile`: no compiling). parts: a comma list of throughput, ncu, scaling, accuracy
# (default throughput,ncu,accuracy), so that two calls can share the work.
# Writes into OUT: gpu.txt, ceilings.csv, throughput.csv (dam_break_3d_benchmark rows of every
# staged build dam_break_3d_benchmark[_<variant>], column physics suffixed _<variant>; builds that
# know cells per support radius run 1 and 2), ncu_rates.csv (one rates launch of base and
# two_phase_full, and of base with 2 cells per support: speed of light, occupancy, launch
# statistics, warp states), roofline.md (benchmarks/roofline/roofline.py on the two CSVs),
# accuracy_gpu.csv (accuracy_benchmark, float) and scaling_gpu.csv (scaling_benchmark, 3D and 2D,
# single_phase and two_phase_full, N from 10^4 up). PROFILE_PHYSICS (a ;-list of "physics sediment",
# e.g. "base 0") narrows the throughput part; PROFILE_STEPS the timed steps of each run (default 20).
stage_profile() {
  out=${1:-build/gpu-out}; budget=${2:-540}; local parts=,${3:-throughput,ncu,accuracy},
  want() { [[ $parts == *",$1,"* ]]; }
  export TWOPHASE_SPH_TEST_DATA="$PWD/tests/data"  # the accuracy benchmark reads the dam-break data there
  gpu_info
  local bin
  if [ -x .gpubin/ceilings_benchmark ] && [ -x .gpubin/dam_break_3d_benchmark ] && [ -x .gpubin/dam_break_3d_benchmark_batched ]; then
    bin=.gpubin; echo "== prebuilt binaries of $(head -1 .gpubin/commit.txt)"
  else
    configure cuda-sm90-variants
    build cuda-sm90-variants ceilings_benchmark dam_break_3d_benchmark dam_break_3d_benchmark_batched
    bin=build/gpu-prebuilt/benchmarks
  fi
  timeout 60 $bin/ceilings_benchmark --out "$out/ceilings.csv"
  if want throughput; then
    rm -f /tmp/thr_*.csv
    local exes=(dam_break_3d_benchmark) f v exe suffix
    for f in $bin/dam_break_3d_benchmark_*; do [ -f "$f" ] && [ -x "$f" ] && exes+=("$(basename "$f")"); done
    # physics first, then the builds: a short budget still compares every build on the base physics
    local physics_list; IFS=';' read -r -a physics_list <<< "${PROFILE_PHYSICS:-base 0;two_phase_full 0.1;two_phase 0.1}"
    for v in "${physics_list[@]}"; do set -- $v
      for exe in "${exes[@]}"; do
        [ "$(left)" -lt 120 ] && break 2
        suffix=${exe#dam_break_3d_benchmark}
        local cps=(); grep -q -a -- "--cells-per-support" $bin/$exe && cps=(--cells-per-support 1,2)
        timeout 150 $bin/$exe --steps "${PROFILE_STEPS:-20}" --warmup 3 --physics $1 --sediment $2 --dx 0.006 --h-over-dx 1.3,2.0 "${cps[@]}" \
          --out /tmp/thr_${exe}_$1.csv 2>&1 | grep -v "^wrote"
        [ -n "$suffix" ] && sed -i "2,\$ s/,$1,/,$1$suffix,/" /tmp/thr_${exe}_$1.csv
      done
    done
    { head -1 -q /tmp/thr_*.csv | head -1; tail -q -n +2 /tmp/thr_*.csv; } > "$out/throughput.csv"
    echo "== throughput done at $(since) s"
  fi
  if want ncu && command -v ncu >/dev/null && [ "$(left)" -gt 90 ]; then
    local run
    for run in "base 1" "two_phase_full 1" "base 2"; do set -- $run; local ph=$1
      [ "$(left)" -lt 90 ] && break
      local cps=(); grep -q -a -- "--cells-per-support" $bin/dam_break_3d_benchmark && cps=(--cells-per-support $2)
      [ "$2" = 2 ] && [ ${#cps[@]} = 0 ] && break
      # match the mangled name: the kernel's plain function name is cub's static_kernel or our
      # pass_kernel, and only its template arguments name the rates functor
      timeout $(( $(left) / 2 )) ncu --csv --page details --kernel-name-base mangled --kernel-name regex:"rates" \
        --launch-skip 4 --launch-count 1 --clock-control none \
        --section SpeedOfLight --section Occupancy --section LaunchStats --section WarpStateStats \
        --section MemoryWorkloadAnalysis --section ComputeWorkloadAnalysis --section InstructionStats \
        $bin/dam_break_3d_benchmark --steps 2 --warmup 1 --physics $ph --sediment 0.1 --dx 0.01 --h-over-dx 1.3 "${cps[@]}" \
        --out /tmp/ncu_bench.csv > "/tmp/ncu_${ph}_cps$2.csv" 2> "/tmp/ncu_${ph}_cps$2.err"
      echo "== ncu $ph, cells per support $2: rc=$? at $(since) s"
    done
    for f in /tmp/ncu_*.csv; do echo "# $(basename $f .csv)"; cat "$f"; done > "$out/ncu_rates.csv"; tail -5 /tmp/ncu_*.err
  fi
  if want scaling && [ -x $bin/scaling_benchmark ] && [ "$(left)" -gt 60 ]; then
    # time per step against N up to 3 × 10^7 particles (about 4 GB of the card at ~120 B each: the
    # scenes are built on the host, which bounds N here, not the card's memory)
    timeout $(( $(left) - 20 )) $bin/scaling_benchmark --dim 3,2 --physics single_phase,two_phase_full \
      --n-target 1e4,1e5,1e6,4e6,1.6e7,3e7 --steps 10 --warmup 3 --out "$out/scaling_gpu.csv" 2>&1 | tail -30
    echo "== scaling rc=$? at $(since) s"
  fi
  if want accuracy && [ -x $bin/accuracy_benchmark ] && [ "$(left)" -gt 60 ]; then
    # run time against error on the GPU, cheapest settings first (rows are written as they finish)
    timeout $(( $(left) - 30 )) $bin/accuracy_benchmark --cases poiseuille,dam_break,hydrostatic,settling \
      --resolutions 20,40 --h-over-dx 1.3,2.0 --precision float --out "$out/accuracy_gpu.csv" 2>&1 | tail -20
    echo "== accuracy rc=$? at $(since) s"
  fi
  [ -f "$out/throughput.csv" ] && python3 benchmarks/roofline/roofline.py --bench "$out/throughput.csv" --ceilings "$out/ceilings.csv" \
    --markdown "$out/roofline.md" 2>&1 | tail -20
  echo "== done at $(since) s"
}

# ---------------------------------------------------------------------------------------------
# scaling OUT [budget_s]: builds scaling_benchmark, then runs 2D and 3D single_phase / two_phase /
# two_phase_full from 1e4 particles up to 3e7 (3D) and 1e8 (2D), one process per configuration
# under `timeout`, writing OUT/scaling_gpu.csv (rows appended as configurations finish) and
# OUT/scaling_gpu.log. Run it again with the same OUT (its CSV copied back in) to resume:
# configurations already in the CSV are not rerun. Every series at one N runs before any series at
# the next, so a budget that runs out leaves all six curves up to the same N. A series stops early
# when a configuration fails or times out, or when its next configuration, predicted from the last
# one as linear in N (whole process: scene build, warm-up, timed steps), would not fit in the
# budget left. Scene building runs on the host CPU and is a large part of the largest
# configurations. Environment: GPU_SCALING_STEPS (20), GPU_SCALING_WARMUP (5), GPU_SCALING_REPEATS
# (2), GPU_SCALING_H (1.3), GPU_SCALING_MAX_N_3D (3e7), GPU_SCALING_MAX_N_2D (1e8).
stage_scaling() {
  out=${1:?usage: scripts/gpu.sh scaling OUT [budget_s]}; budget=${2:-540}
  local steps=${GPU_SCALING_STEPS:-20} warmup=${GPU_SCALING_WARMUP:-5} repeats=${GPU_SCALING_REPEATS:-2}
  local h=${GPU_SCALING_H:-1.3} max3=${GPU_SCALING_MAX_N_3D:-3e7} max2=${GPU_SCALING_MAX_N_2D:-1e8}
  local csv="$out/scaling_gpu.csv" log="$out/scaling_gpu.log"
  gpu_info; configure cuda-sm90; build cuda-sm90 scaling_benchmark | tee -a "$log"
  local b=build/gpu/benchmarks/scaling_benchmark
  local ns="1e4 3e4 1e5 3e5 1e6 3e6 1e7 3e7 1e8"
  local series="2:single_phase 2:two_phase 2:two_phase_full 3:single_phase 3:two_phase 3:two_phase_full"
  declare -A last_n last_s stopped done_
  local tmp; tmp=$(mktemp -d)
  local have_header=0 key n secs s d p max l pred t0 rc dt
  if [ -s "$csv" ]; then  # a later call resumes: configurations in the CSV are kept, not rerun
    have_header=1
    while read -r key n secs; do done_[$key]=1; last_n[${key%:*}]=$n; last_s[${key%:*}]=$secs; done < <(awk -F, -v w="$warmup" -v st="$steps" -v r="$repeats" '
      NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
      # the whole process, estimated: scene build + warm-up, phase-timed and timed runs + start-up
      { printf "%s:%s:%d %d %.1f\n", $c["dim"], $c["physics"], $c["n_target"], $c["n_target"], $c["setup_s"] + (w + st + r * st) * $c["seconds_per_step"] + 3 }' "$csv")
    echo "== resuming: $(( $(wc -l < "$csv") - 1 )) rows in $csv" | tee -a "$log"
  fi
  for n in $ns; do
    for s in $series; do
      d=${s%%:*}; p=${s#*:}
      [ -n "${stopped[$s]:-}" ] && continue
      [ -n "${done_[$s:$(awk -v n="$n" 'BEGIN { print n + 0 }')]:-}" ] && continue
      max=$max3; [ "$d" = 2 ] && max=$max2
      awk -v n="$n" -v m="$max" 'BEGIN { exit !(n + 0 <= m + 0) }' || continue
      l=$(left)
      if [ -n "${last_s[$s]:-}" ]; then  # predicted seconds: linear in N from the last configuration
        pred=$(awk -v t="${last_s[$s]}" -v a="${last_n[$s]}" -v n="$n" 'BEGIN { printf "%d", t * n / a + 1 }')
        if [ "$pred" -gt $(( l - 10 )) ]; then
          echo "== ${d}D $p: stop before N $n (predicted ${pred} s, ${l} s left)" | tee -a "$log"; stopped[$s]=1; continue
        fi
      fi
      [ "$l" -lt 20 ] && { echo "== budget spent at $(since) s" | tee -a "$log"; break 2; }
      t0=$(date +%s.%N)
      timeout $(( l - 5 )) "$b" --dim "$d" --physics "$p" --n-target "$n" --h-over-dx "$h" --steps "$steps" \
        --warmup "$warmup" --repeats "$repeats" --out "$tmp/one.csv" 2>&1 | grep -E "^\[|error" | tee -a "$log"
      rc=${PIPESTATUS[0]}
      dt=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
      if [ "$rc" != 0 ]; then
        echo "== ${d}D $p N $n: rc=$rc after ${dt} s (124: timed out); series stopped" | tee -a "$log"; stopped[$s]=1; continue
      fi
      if [ "$have_header" = 0 ]; then cat "$tmp/one.csv" > "$csv"; have_header=1; else tail -n +2 "$tmp/one.csv" >> "$csv"; fi
      last_n[$s]=$n; last_s[$s]=$dt
    done
  done
  rm -rf "$tmp"
  echo "== done at $(since) s: $(( $(wc -l < "$csv") - 1 )) rows in $csv" | tee -a "$log"
}

case "$stage" in
  prebuild) stage_prebuild "$@" ;;
  test) stage_test "$@" ;;
  quick) stage_quick "$@" ;;
  all) stage_all "$@" ;;
  validation) stage_validation "$@" ;;
  two-phase) stage_two_phase "$@" ;;
  profile) stage_profile "$@" ;;
  scaling) stage_scaling "$@" ;;
  *) usage ;;
esac
