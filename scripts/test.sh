#!/usr/bin/env bash
# Builds and runs the tests on the host backend (OpenMP), CMake preset host-omp: unit tests (1, 2
# and 4 threads), validations (CI label; the long versions are `ctest --preset host-omp-full`),
# compile-fail tests, header self-containment and include layers, install-and-consume, example and
# benchmark smoke runs.
#   scripts/test.sh [BUILD_DIR]   (default build/test-omp, the preset's folder)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
build=${1:-build/test-omp}
# Ninja builds in parallel across targets; the presets leave the generator to CMAKE_GENERATOR.
[ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null && export CMAKE_GENERATOR=Ninja
cmake --preset host-omp -B "$build"
cmake --build "$build" -j"$(nproc)"
ctest --preset host-omp --test-dir "$build" -j"$(nproc)"
