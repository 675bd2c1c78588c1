cmake_minimum_required(VERSION 3.25)

project(twophase_sph
  VERSION 0.1.0
  DESCRIPTION "Header-only two-phase SPH (Shi, Yu & Dalrymple 2017) for sediment transport in free-surface flows"
  LANGUAGES CXX)

include(CMakePackageConfigHelpers)
include(FeatureSummary)
include(GNUInstallDirs)

# ---------------------------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------------------------
option(TWOPHASE_SPH_ENABLE_TESTS "Build the tests (ctest)" OFF)
option(TWOPHASE_SPH_ENABLE_EXAMPLES "Build the examples" OFF)
option(TWOPHASE_SPH_ENABLE_BENCHMARKS "Build the benchmark executables" OFF)
option(TWOPHASE_SPH_BENCHMARK_VARIANTS "Also build the A/B variants of the 3D benchmark (batched, launch bounds, fast math)" OFF)
option(TWOPHASE_SPH_WERROR "Treat warnings in our own code as errors" OFF)
option(TWOPHASE_SPH_USE_CCACHE "Compile through ccache when it is found (unless a compiler launcher is set)" ON)
set(TWOPHASE_SPH_DEVICE_SYSTEM "" CACHE STRING
  "thrust device system for tests, examples and benchmarks: CUDA, OMP or CPP (default: OMP, or CUDA if -DCMAKE_CUDA_ARCHITECTURES is given)")
set_property(CACHE TWOPHASE_SPH_DEVICE_SYSTEM PROPERTY STRINGS CUDA OMP CPP)
set(TWOPHASE_SPH_DEPS_DIR "" CACHE PATH
  "Folder made by scripts/stage_deps.sh (Eigen and Catch2 headers) for machines without a package registry")

# ccache: a rebuild after a change recompiles only what the change touched, a clean rebuild of an
# unchanged tree (another build folder, a fresh clone at the same path) takes seconds.
find_program(TWOPHASE_SPH_CCACHE ccache)
if(TWOPHASE_SPH_USE_CCACHE AND TWOPHASE_SPH_CCACHE)
  foreach(_tps_lang CXX CUDA)
    if(NOT CMAKE_${_tps_lang}_COMPILER_LAUNCHER)
      set(CMAKE_${_tps_lang}_COMPILER_LAUNCHER "${TWOPHASE_SPH_CCACHE}")
    endif()
  endforeach()
endif()

if(TWOPHASE_SPH_DEPS_DIR)
  list(PREPEND CMAKE_PREFIX_PATH "${TWOPHASE_SPH_DEPS_DIR}")
endif()

# ---------------------------------------------------------------------------------------------
# Dependencies of the library itself: Eigen (required), thrust (from the CUDA toolkit's CCCL)
# ---------------------------------------------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set_package_properties(Eigen3 PROPERTIES TYPE REQUIRED PURPOSE "fixed-size vector types")

find_package(Thrust CONFIG QUIET
  HINTS "${CUDAToolkit_ROOT}/lib64/cmake/thrust" /usr/local/cuda/lib64/cmake/thrust)
if(NOT Thrust_FOUND)
  message(FATAL_ERROR
    "twophase_sph needs thrust (CCCL, shipped with the CUDA Toolkit). Not found: pass "
    "-DThrust_DIR=<cuda>/lib64/cmake/thrust, e.g. -DThrust_DIR=/usr/local/cuda/lib64/cmake/thrust")
endif()

# ---------------------------------------------------------------------------------------------
# The INTERFACE library. The device system is NOT baked in: consumers link a thrust target.
# ---------------------------------------------------------------------------------------------
configure_file(cmake/config.hpp.in "${PROJECT_BINARY_DIR}/include/twophase_sph/config.hpp" @ONLY)

add_library(twophase_sph INTERFACE)
add_library(twophase_sph::twophase_sph ALIAS twophase_sph)
target_compile_features(twophase_sph INTERFACE cxx_std_20)
target_include_directories(twophase_sph INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(twophase_sph INTERFACE Eigen3::Eigen)
# nvcc: Eigen's constexpr functions are called from device code; extended lambdas for users.
target_compile_options(twophase_sph INTERFACE
  $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr --extended-lambda>)

install(TARGETS twophase_sph EXPORT twophase_sph_targets)
install(DIRECTORY include/twophase_sph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES "${PROJECT_BINARY_DIR}/include/twophase_sph/config.hpp"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twophase_sph)
set(TWOPHASE_SPH_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/twophase_sph)
install(EXPORT twophase_sph_targets NAMESPACE twophase_sph:: DESTINATION ${TWOPHASE_SPH_CMAKE_DIR})
configure_package_config_file(cmake/twophase_sphConfig.cmake.in
  "${PROJECT_BINARY_DIR}/twophase_sphConfig.cmake"
  INSTALL_DESTINATION ${TWOPHASE_SPH_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/twophase_sphConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES
  "${PROJECT_BINARY_DIR}/twophase_sphConfig.cmake"
  "${PROJECT_BINARY_DIR}/twophase_sphConfigVersion.cmake"
  cmake/twophase_sph_backend.cmake
  cmake/twophase_sph_hdf5.cmake
  DESTINATION ${TWOPHASE_SPH_CMAKE_DIR})

# ---------------------------------------------------------------------------------------------
# Our own executables: one device system per build tree
# ---------------------------------------------------------------------------------------------
if(TWOPHASE_SPH_ENABLE_TESTS OR TWOPHASE_SPH_ENABLE_EXAMPLES OR TWOPHASE_SPH_ENABLE_BENCHMARKS)
  include(cmake/twophase_sph_backend.cmake)
  twophase_sph_setup_backend("${TWOPHASE_SPH_DEVICE_SYSTEM}")
  set(TWOPHASE_SPH_DEVICE_SYSTEM "${TWOPHASE_SPH_BACKEND}" CACHE STRING "" FORCE)
  message(STATUS "twophase_sph: device system ${TWOPHASE_SPH_BACKEND}")

  # Warnings for our own sources only (never for Eigen/thrust/Catch2, which come in as SYSTEM).
  add_library(twophase_sph_warnings INTERFACE)
  if(TWOPHASE_SPH_BACKEND STREQUAL "CUDA")
    target_compile_options(twophase_sph_warnings INTERFACE
      $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>
      $<$<AND:$<COMPILE_LANGUAGE:CUDA>,$<BOOL:${TWOPHASE_SPH_WERROR}>>:-Werror=all-warnings>)
  else()
    target_compile_options(twophase_sph_warnings INTERFACE -Wall -Wextra -pedantic
      $<$<BOOL:${TWOPHASE_SPH_WERROR}>:-Werror>)
  endif()
endif()

if(TWOPHASE_SPH_ENABLE_TESTS OR TWOPHASE_SPH_ENABLE_EXAMPLES OR TWOPHASE_SPH_ENABLE_BENCHMARKS)
  # Optional HDF5 snapshots/checkpoints (io/hdf5_file.hpp ...): target twophase_sph_hdf5 if found.
  include(cmake/twophase_sph_hdf5.cmake)
  # Optional MPI domain decomposition (twophase_sph/mpi/): target twophase_sph_mpi if found.
  include(cmake/twophase_sph_mpi.cmake)
endif()

if(TWOPHASE_SPH_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TWOPHASE_SPH_ENABLE_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TWOPHASE_SPH_ENABLE_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

feature_summary(WHAT ALL)
