#!/usr/bin/env bash
# Stages the headers the build needs (Eigen 3.4 with its CMake config, Catch2 v2 single header)
# into an ignored folder to copy along to a GPU machine that has no package registry.
#   scripts/stage_deps.sh [DEST]      (default DEST: .deps)
# Then, on the GPU machine: cmake ... -DTWOPHASE_SPH_DEPS_DIR=$PWD/.deps
set -euo pipefail
dest=${1:-.deps}
need=()
[ -f /usr/include/eigen3/Eigen/Core ] || need+=(libeigen3-dev)
[ -f /usr/include/catch2/catch.hpp ] || need+=(catch2)
if [ ${#need[@]} -gt 0 ]; then
  echo "stage_deps: installing ${need[*]} with apt-get"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
rm -rf "$dest"
mkdir -p "$dest/include/catch2" "$dest/share/eigen3"
cp -r /usr/include/eigen3 "$dest/include/eigen3"
cp -r /usr/share/eigen3/cmake "$dest/share/eigen3/cmake"
cp /usr/include/catch2/catch.hpp "$dest/include/catch2/catch.hpp"
echo "stage_deps: staged Eigen $(sed -n 's/#define EIGEN_\(WORLD\|MAJOR\|MINOR\)_VERSION \([0-9]*\)/\2/p' \
  /usr/include/eigen3/Eigen/src/Core/util/Macros.h | paste -sd.) and Catch2 v2 into $dest ($(du -sh "$dest" | cut -f1))"
