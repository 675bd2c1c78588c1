#!/usr/bin/env bash
# GPU scaling sweep, time-boxed (a budget of seconds):
#   scripts/gpu_scaling.sh OUT_DIR [budget_s]      (budget default 540 s, counted from the start)
# Configures build/gpu (Ninja, CUDA, sm_90: the cmake line of scripts/gpu_two_phase.sh), builds
# scaling_benchmark, then runs 2D and 3D single_phase / two_phase / two_phase_full from 1e4
# particles up to 3e7 (3D) and 1e8 (2D), one process per configuration under `timeout`, writing
# OUT_DIR/scaling_gpu.csv (rows appended as configurations finish) and OUT_DIR/scaling_gpu.log.
# Run it again with the same OUT_DIR (its CSV copied back in) to resume: configurations already in
# the CSV are not rerun.
# Order: every series at one N before any series at the next, so a budget that runs out leaves
# all six curves up to the same N. A series stops early when a configuration fails or times out,
# or when its next configuration, predicted from the last one as linear in N (whole process:
# scene build, warm-up, timed steps), would not fit in the budget left.
# The first call on a fresh machine spends a few minutes compiling (one translation unit, one
# core); a second call on the warm machine finds the build up to date and measures for the whole
# budget. Scene building runs on the host CPU and is a large part of the largest configurations
# (scenes::add_walls fills the whole tank lattice: about 8 lattice points per particle in 2D). Environment: GPU_SCALING_STEPS (20), GPU_SCALING_WARMUP (5), GPU_SCALING_REPEATS (2),
# GPU_SCALING_H (1.3), GPU_SCALING_MAX_N_3D (3e7), GPU_SCALING_MAX_N_2D (1e8).
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/gpu_scaling.sh OUT_DIR [budget_s]}; budget=${2:-540}
steps=${GPU_SCALING_STEPS:-20}; warmup=${GPU_SCALING_WARMUP:-5}; repeats=${GPU_SCALING_REPEATS:-2}
h=${GPU_SCALING_H:-1.3}; max3=${GPU_SCALING_MAX_N_3D:-3e7}; max2=${GPU_SCALING_MAX_N_2D:-1e8}
start=$(date +%s)
left() { echo $(( budget - ($(date +%s) - start) )); }
mkdir -p "$out"
csv="$out/scaling_gpu.csv"; log="$out/scaling_gpu.log"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S . -B build/gpu "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DTWOPHASE_SPH_DEPS_DIR="$PWD/.deps" -DTWOPHASE_SPH_WERROR=ON \
  -DTWOPHASE_SPH_ENABLE_TESTS=ON -DTWOPHASE_SPH_ENABLE_EXAMPLES=ON -DTWOPHASE_SPH_ENABLE_BENCHMARKS=ON \
  > "$out/configure.log" 2>&1 || { tail -40 "$out/configure.log"; exit 1; }
cmake --build build/gpu -j"$(nproc)" --target scaling_benchmark > "$out/build.log" 2>&1 || { grep -E 'error' -A5 "$out/build.log" | head -60; exit 1; }
echo "== built in $(( $(date +%s) - start )) s" | tee -a "$log"
b=build/gpu/benchmarks/scaling_benchmark

ns="1e4 3e4 1e5 3e5 1e6 3e6 1e7 3e7 1e8"
series="2:single_phase 2:two_phase 2:two_phase_full 3:single_phase 3:two_phase 3:two_phase_full"
declare -A last_n last_s stopped done_
tmp=$(mktemp -d)
have_header=0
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
    [ "$l" -lt 20 ] && { echo "== budget spent at $(( $(date +%s) - start )) s" | tee -a "$log"; break 2; }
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
echo "== done at $(( $(date +%s) - start )) s: $(( $(wc -l < "$csv") - 1 )) rows in $csv" | tee -a "$log"
