#!/usr/bin/env bash
# Instruction mix of every SPH pass kernel of one translation unit, from its PTX (nvcc --keep;
# this machine has no cuobjdump): no GPU needed. Usage (from the repository root, after configuring a CUDA
# build with Ninja):
#   benchmarks/roofline/kernel_ptx.sh BUILD_DIR TARGET [SOURCE_SUBSTRING] > table.md
#   e.g. benchmarks/roofline/kernel_ptx.sh build/gpu-prebuilt dam_break_3d_benchmark
# KERNEL_PTX_FLAGS adds compiler flags (e.g. -use_fast_math, -DDAM_BREAK_3D_PASS_MIN_BLOCKS=3 for dam_break_3d_benchmark).
# Per kernel: all PTX instructions; IEEE single-precision divisions (div.rn.f32: on sm_90 each
# becomes a reciprocal on the transcendental unit, Newton steps, a check and an out-of-line slow
# path, about ten instructions); square roots (IEEE sqrt.rn is a similar sequence); log and exp
# (lg2/ex2, what logf and powf expand to); FP32 add/mul/fma; global loads. Static counts: the
# neighbour loop body is a part of them, but a change to the pair arithmetic moves them one for
# one. Read next to kernel_resources.sh (registers, spills) and the Nsight Compute profile.
# Uses its own /tmp/kernel_ptx.* files (kernel_resources.sh uses /tmp/kernel_resources.*).
set -eu
build=$1 target=$2 source=${3:-$2}
. "$(dirname "$0")/pass_kernels.sh"
if [ "${KERNEL_PTX_REUSE:-0}" != 1 ]; then  # KERNEL_PTX_REUSE=1: tabulate the last compile's PTX again
  cmd=$(compile_command "$build" "$target" "$source" /tmp/kernel_ptx.o) || exit 2
  rm -rf /tmp/kernel_ptx.d && mkdir -p /tmp/kernel_ptx.d
  (cd "$build" && eval "$cmd --keep --keep-dir /tmp/kernel_ptx.d ${KERNEL_PTX_FLAGS:-}") > /tmp/kernel_ptx.log 2>&1 || { tail -20 /tmp/kernel_ptx.log >&2; exit 1; }
fi
ptx=$(ls /tmp/kernel_ptx.d/*.ptx | head -1)
echo "| pass | closures | PTX instructions | IEEE divisions (div.rn.f32) | square roots | log/exp (lg2, ex2) | FP32 add/mul/fma | global loads |"
echo "|---|---|---|---|---|---|---|---|"
awk '/^\.visible \.entry|^\.entry/ { name = $3; sub(/\(.*/, "", name); n = div = sq = lg = fp = ldg = 0; inside = 1; next }
     inside && /^}/ { print name "\t" n "\t" div "\t" sq "\t" lg "\t" fp "\t" ldg; inside = 0; next }
     inside && /^\t[a-z@]/ && /;/ { n++; if (/div\.rn\.f32/) div++; if (/sqrt\.[a-z]+\.f32/) sq++;
                                   if (/(lg2|ex2)\.approx/) lg++; if (/\t(add|sub|mul|fma)\.[a-z.]*f32/) fp++;
                                   if (/ld\.global/) ldg++ }' "$ptx" |
while IFS=$'\t' read -r mangled n div sq lg fp ldg; do
  op=$(pass_operator "$mangled")
  [ -n "$op" ] || continue
  echo "| $op | $(pass_closures "$mangled")| $n | $div | $sq | $lg | $fp | $ldg |"
done | sort -u
