/// \file execution.hpp
/// \brief Memory spaces and the thrust execution policies that go with them.
///
/// `memory::device` stores fields in `thrust::device_vector` and runs work with `thrust::device`:
/// that is CUDA, OpenMP or serial C++ depending on THRUST_DEVICE_SYSTEM, chosen by the consumer's
/// build (thrust_create_target). `memory::host` uses `thrust::host_vector` and `thrust::host`.
#pragma once

#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/scratch_pool.hpp"

#include <thrust/device_vector.h>
#include <thrust/execution_policy.h>
#include <thrust/host_vector.h>

#include <fstream>
#include <stdexcept>
#include <string>

#if TWOPHASE_SPH_DETAIL_CUDA_COMPILER
#include <cuda_runtime_api.h>
#endif
#if TWOPHASE_SPH_DETAIL_CUDA_COMPILER && THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
#include <thrust/system/cuda/execution_policy.h>
#define TWOPHASE_SPH_DETAIL_DEVICE_POLICY thrust::cuda::par_nosync
#else
#define TWOPHASE_SPH_DETAIL_DEVICE_POLICY thrust::device
#endif

namespace twophase_sph::memory {

/// Storage in thrust's device system (GPU memory under CUDA, host memory under OMP/CPP).
///
/// Under CUDA the policy is `thrust::cuda::par_nosync`: a for_each, gather or copy returns as
/// soon as its kernel is queued (plain `thrust::device` waits for the device after every
/// algorithm, which made a small scene's step cost tens of waits). Algorithms that hand a value
/// to the host (reduce, find_if) still wait, and every copy to the host waits for the work queued
/// before it on the default stream, so host code always sees finished results.
struct device {
  template <class T>
  using vector = thrust::device_vector<T>;
  static auto policy() { return TWOPHASE_SPH_DETAIL_DEVICE_POLICY; }
  /// The same policy with thrust's temporary storage taken from `pool` (a memory::scratch_pool).
  template <class Pool>
  static auto policy(Pool& pool) {
    return TWOPHASE_SPH_DETAIL_DEVICE_POLICY(pool);
  }
  static constexpr const char* name = "device";
};

/// Storage in host memory, work run by thrust's host system.
struct host {
  template <class T>
  using vector = thrust::host_vector<T>;
  static auto policy() { return thrust::host; }
  template <class Pool>
  static auto policy(Pool& pool) {
    return thrust::host(pool);
  }
  static constexpr const char* name = "host";
};

}  // namespace twophase_sph::memory

namespace twophase_sph {

/// Name of the device system this translation unit was compiled for: "CUDA", "OMP", "TBB" or "CPP".
inline const char* device_system_name() {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
  return "CUDA";
#elif THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_OMP
  return "OMP";
#elif THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_TBB
  return "TBB";
#else
  return "CPP";
#endif
}

/// Throws std::runtime_error naming `what` if the last CUDA call or kernel launch failed.
/// No-op on host backends.
inline void check_device(const char* what) {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
  cudaError_t err = cudaGetLastError();
  if (err == cudaSuccess) err = cudaDeviceSynchronize();
  if (err != cudaSuccess)
    throw std::runtime_error(std::string("CUDA error after ") + what + ": " + cudaGetErrorString(err));
#else
  (void)what;
#endif
}

/// Throws std::runtime_error naming `what` if a kernel launch failed, without waiting for the
/// device (the hot path: an error in the kernel itself surfaces at the next synchronising call).
inline void check_launch(const char* what) {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
  const cudaError_t err = cudaGetLastError();
  if (err != cudaSuccess)
    throw std::runtime_error(std::string("CUDA error after ") + what + ": " + cudaGetErrorString(err));
#else
  (void)what;
#endif
}

/// Waits until all device work has finished (for timing); throws on a CUDA error.
inline void synchronize() { check_device("synchronize"); }

/// Name of the processor the device system runs on (GPU name under CUDA, else the CPU model).
inline std::string device_name() {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
  int dev = 0;
  cudaDeviceProp prop{};
  if (cudaGetDevice(&dev) == cudaSuccess && cudaGetDeviceProperties(&prop, dev) == cudaSuccess) return prop.name;
  return "unknown CUDA device";
#else
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      auto pos = line.find(':');
      if (pos != std::string::npos) return line.substr(line.find_first_not_of(' ', pos + 1));
    }
  }
  return "unknown CPU";
#endif
}

}  // namespace twophase_sph
