#!/usr/bin/env bash
# Builds, on this (GPU-less) machine, the CUDA binaries of a GPU run and stages them in
# .gpubin/ (git-ignored through .git/info/exclude) to copy to the GPU machine, so that a GPU
# run spends its minutes running rather than compiling:
#   scripts/gpu_prebuild.sh [validation|profile]     (default validation)
#     validation: then `bash scripts/gpu_prebuilt_run.sh $OUT 500` there, with .gpubin copied along
#     profile:    then `bash scripts/gpu_profile.sh $OUT 500` there, with .gpubin copied along
# Each set is also packed as .gpubin_pack/<set>.tar.gz (gzip takes the ~39 MB validation set to
# 12 MB and the ~55 MB profile set to 19 MB), so that both travel as one copy of .gpubin_pack
# under 64 MiB with the ~11 MB tree; a command on the GPU machine then starts with
#   rm -rf .gpubin && mkdir .gpubin && tar -C .gpubin -xzf .gpubin_pack/<set>.tar.gz && ...
# Same CUDA 13.0 toolkit and sm_90 as the GPU machine; the CUDA runtime is linked statically.
# The binaries need the device's own libhdf5_serial.so.103 and libmpi.so.40 (same sonames on
# Debian 12 and Ubuntu 24.04); gpu_prebuilt_run.sh checks with ldd and says what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=${1:-validation}
case "$set_name" in
  validation) targets=(neighbours_test_cell_list validation_test_cells_per_support validation_test_restart
                       validation_test_two_phase_backends
                       validation_test_settling_column validation_test_poiseuille_2d validation_test_hydrostatic
                       validation_test_dam_break_2d spheric_test2_3d mpi_test_decomposed_runs) ;;
  profile) targets=(ceilings_benchmark dam_break_3d_benchmark dam_break_3d_benchmark_batched dam_break_3d_benchmark_lb3
                    dam_break_3d_benchmark_fastmath accuracy_benchmark scaling_benchmark) ;;
  *) echo "gpu_prebuild: unknown set '$set_name' (validation or profile)" >&2; exit 2 ;;
esac
export PATH=/usr/local/cuda/bin:$PATH
build=build/gpu-prebuilt
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S . -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DTWOPHASE_SPH_DEVICE_SYSTEM=CUDA \
  -DCMAKE_CUDA_ARCHITECTURES=90 -DTWOPHASE_SPH_WERROR=ON -DTWOPHASE_SPH_ENABLE_TESTS=ON \
  -DTWOPHASE_SPH_ENABLE_EXAMPLES=ON -DTWOPHASE_SPH_ENABLE_BENCHMARKS=ON > /dev/null
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
for d in /.gpubin/ /.gpubin_pack/; do grep -qx "$d" .git/info/exclude 2>/dev/null || echo "$d" >> .git/info/exclude; done
rm -rf .gpubin && mkdir -p .gpubin
for t in "${targets[@]}"; do
  f=$(find "$build" -type f -name "$t" -perm -u+x | head -1)
  [ -n "$f" ] || { echo "gpu_prebuild: $t was not built" >&2; exit 1; }
  cp "$f" .gpubin/
done
{ git rev-parse HEAD; echo "set: $set_name"; } > .gpubin/commit.txt
git diff --quiet HEAD -- include tests examples benchmarks || echo "(with uncommitted changes)" >> .gpubin/commit.txt
tree_mb=$(( $(git ls-files -z | xargs -0 du -cb 2>/dev/null | tail -1 | cut -f1) / 1048576 ))
bin_mb=$(( $(du -sb .gpubin | cut -f1) / 1048576 ))
echo "gpu_prebuild: staged the $set_name set (${#targets[@]} binaries of $(head -1 .gpubin/commit.txt)) in .gpubin: $bin_mb MiB + $tree_mb MiB of tree"
mkdir -p .gpubin_pack && tar -C .gpubin -czf ".gpubin_pack/$set_name.tar.gz" .
pack_mb=$(( $(du -cb .gpubin_pack/*.tar.gz | tail -1 | cut -f1) / 1048576 ))
echo "gpu_prebuild: packed .gpubin_pack/$set_name.tar.gz; every pack there: $pack_mb MiB"
[ $(( pack_mb + tree_mb )) -lt 62 ] || echo "gpu_prebuild: WARNING: the packs and the tree are over 64 MiB; remove a pack if your upload is limited" >&2
