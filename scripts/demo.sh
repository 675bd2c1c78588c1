#!/usr/bin/env bash
# Builds the examples on the host backend (OpenMP; CMake preset demo) and runs the demo: a
# two-phase sand dump (a block of sand-water mixture released under the surface of a tank,
# embedded default scene, ~10 k particles, about two minutes on 2 cores).
# Results go to results/sand_dump_2d/: cloud.csv, summary.json, config.toml, sand_dump.xdmf (+ .h5
# files, for ParaView); the pictures (frames/*.png, sand_dump.gif, cloud.png) are drawn from them by
# python/twophase_sph_plot (matplotlib).
#   scripts/demo.sh [sand_dump_2d arguments, e.g. --dx 0.01 --t-end 1.0 --grain-size 0.0005]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
[ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null && export CMAKE_GENERATOR=Ninja
cmake --preset demo >/dev/null
cmake --build --preset demo -j"$(nproc)"
# ~10 k particles: two threads help; passive waits keep idle threads off the cores.
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
build/demo/examples/sand_dump_2d --out results/sand_dump_2d "$@"
# the pictures, with Debian's python (matplotlib, h5py, Pillow)
PYTHONPATH=python MPLBACKEND=Agg /usr/bin/python3 -m twophase_sph_plot demo results/sand_dump_2d
echo "demo: frames in results/sand_dump_2d/frames/, animation results/sand_dump_2d/sand_dump.gif," \
     "cloud front results/sand_dump_2d/cloud.png"
