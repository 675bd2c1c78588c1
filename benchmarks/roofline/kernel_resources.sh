#!/usr/bin/env bash
# Registers, stack frame and spills of every SPH pass kernel of one translation unit, from ptxas'
# resource report: no GPU needed. Usage (from the repository root, after configuring a CUDA build):
#   benchmarks/roofline/kernel_resources.sh BUILD_DIR TARGET [SOURCE_SUBSTRING]
#   e.g. benchmarks/roofline/kernel_resources.sh build/gpu-prebuilt dam_break_3d_benchmark
# It recompiles TARGET's object (SOURCE_SUBSTRING picks it: default the target's name) with
# --resource-usage into /tmp and prints one line per pass kernel (operator, whether it runs on a
# selection of the particles, the closures in its type, registers, stack, spill stores and loads).
# KERNEL_RESOURCES_FLAGS adds compiler flags (e.g. -DDAM_BREAK_3D_PASS_MIN_BLOCKS=4 for a variant of dam_break_3d_benchmark).
# Spills inside the neighbour loop become local-memory traffic per pair: read this next to the
# Nsight Compute profile (scripts/gpu.sh profile).
set -eu  # no pipefail: head and grep -m1 end their pipes early on purpose
build=$1 target=$2 source=${3:-$2}
. "$(dirname "$0")/pass_kernels.sh"
cmd=$(compile_command "$build" "$target" "$source" /tmp/kernel_resources.o) || exit 2
(cd "$build" && eval "$cmd --resource-usage ${KERNEL_RESOURCES_FLAGS:-}") > /tmp/kernel_resources.log 2>&1
awk '/Compiling entry function/ { match($0, /'"'"'[^'"'"']*'"'"'/); name = substr($0, RSTART + 1, RLENGTH - 2) }
     /bytes stack frame/ { st = $0 }
     /Used [0-9]+ registers/ { print name "\t" $5 "\t" st }' /tmp/kernel_resources.log | grep "for_each\|pass_kernel" |
while IFS=$'\t' read -r name regs st; do
  op=$(pass_operator "$name")
  [ -n "$op" ] || continue
  [[ $name == *at_selection* ]] && on=selection || on=all
  stack=$(sed 's/^ *//; s/ bytes stack frame, / B stack, /; s/ bytes spill stores, / B spill stores, /; s/ bytes spill loads/ B spill loads/' <<< "$st")
  echo "operators::$op ($on) | $(pass_closures "$name")| $regs registers | $stack"
done | sort -u
