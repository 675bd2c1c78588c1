/// \file particle_selection.hpp
/// \brief Which particles a per-particle pass visits: a contiguous range, or a list of indices
///        (the interior or border particles of a decomposed run's overlapped evaluation).
#pragma once

#include "twophase_sph/core/execution.hpp"
#include "twophase_sph/core/macros.hpp"

#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>

#include <cstdint>
#include <type_traits>

/// Minimum resident blocks per SM asked of the CUDA compiler for every per-particle pass (the
/// second argument of __launch_bounds__, with blocks of TWOPHASE_SPH_PASS_BLOCK threads): ptxas
/// then holds each pass under 65536 / (block × blocks) registers, spilling if it must. 0 (the
/// default): the passes run through thrust::for_each, whose kernel bounds only the block size.
/// A knob for measuring occupancy against spills on a GPU (benchmarks/NOTES.md); no effect on
/// host backends.
#ifndef TWOPHASE_SPH_PASS_MIN_BLOCKS
#define TWOPHASE_SPH_PASS_MIN_BLOCKS 0
#endif
/// Threads per block of the passes when TWOPHASE_SPH_PASS_MIN_BLOCKS > 0.
#ifndef TWOPHASE_SPH_PASS_BLOCK
#define TWOPHASE_SPH_PASS_BLOCK 256
#endif

namespace twophase_sph {

/// Particles [first, first + count), or, when `index` is not null, particles index[0 .. count)
/// (a pointer into memory of the pass's space: device memory under a device backend).
struct particle_selection {
  const std::uint32_t* index = nullptr;
  int first = 0;
  int count = 0;

  static particle_selection range(int first, int count) { return {nullptr, first, count}; }
  static particle_selection list(const std::uint32_t* index, int count) { return {index, 0, count}; }
  bool empty() const { return count <= 0; }
  /// The k-th part of `parts` (as even as whole particles allow) of this selection.
  particle_selection part(int k, int parts) const {
    const long a = long(count) * k / parts, b = long(count) * (k + 1) / parts;
    return index ? list(index + a, int(b - a)) : range(first + int(a), int(b - a));
  }
};

namespace detail {
/// Calls f(particle) for the i-th particle of a selection.
template <class F>
struct at_selection {
  F f;
  const std::uint32_t* index;
  int first;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const { f(index ? int(index[i]) : first + i); }
};

#if TWOPHASE_SPH_DETAIL_CUDA_COMPILER && THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA && TWOPHASE_SPH_PASS_MIN_BLOCKS > 0
/// One thread per selected particle, under the launch bounds above.
template <class F>
__global__ void __launch_bounds__(TWOPHASE_SPH_PASS_BLOCK, TWOPHASE_SPH_PASS_MIN_BLOCKS) pass_kernel(F f, int n) {
  const int i = int(blockIdx.x) * TWOPHASE_SPH_PASS_BLOCK + int(threadIdx.x);
  if (i < n) f(i);
}
#define TWOPHASE_SPH_DETAIL_OWN_PASS_KERNEL 1
#else
#define TWOPHASE_SPH_DETAIL_OWN_PASS_KERNEL 0
#endif
}  // namespace detail

/// Runs the per-particle functor `f` (callable as f(int) on the policy's side) on every particle
/// of `s`, with the execution policy `policy` (Space::policy()).
template <class Policy, class F>
void for_each_selected(Policy&& policy, const particle_selection& s, const F& f) {
  if (s.empty()) return;
  const detail::at_selection<F> g{f, s.index, s.first};
#if TWOPHASE_SPH_DETAIL_OWN_PASS_KERNEL
  if constexpr (std::is_same_v<std::decay_t<Policy>, std::decay_t<decltype(memory::device::policy())>>) {
    // the default stream, as thrust's par_nosync: queued after the work before it
    detail::pass_kernel<<<(s.count + TWOPHASE_SPH_PASS_BLOCK - 1) / TWOPHASE_SPH_PASS_BLOCK, TWOPHASE_SPH_PASS_BLOCK>>>(
        g, s.count);
    check_launch("a per-particle pass");
  } else
#endif
  {
    thrust::for_each(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(s.count), g);
  }
}

}  // namespace twophase_sph
