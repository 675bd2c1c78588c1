/// \file particle_selection.hpp
/// \brief Which particles a per-particle pass visits: a contiguous range, or a list of indices
///        (the interior or border particles of a decomposed run's overlapped evaluation).
#pragma once

#include "twophase_sph/core/execution.hpp"
#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/options.hpp"

#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>

#include <cstdint>
#include <type_traits>

namespace twophase_sph {

/// How the per-particle passes are launched on a CUDA device.
/// \tparam MinBlocks minimum resident blocks per SM asked of the CUDA compiler for every pass (the
///         second argument of __launch_bounds__, with blocks of `Block` threads): ptxas then holds
///         each pass under 65536 / (block × blocks) registers, spilling if it must. 0 (the
///         default): the passes run through thrust::for_each, whose kernel bounds only the block
///         size. A knob for measuring occupancy against spills on a GPU (benchmarks/NOTES.md); no
///         effect on host backends.
/// \tparam Block threads per block of the passes when MinBlocks > 0 [256].
/// Chosen per physics with the option tps::pass_launch<MinBlocks, Block>.
template <int MinBlocks = 0, int Block = 256>
struct launch_bounds {
  static_assert(MinBlocks >= 0, "twophase_sph: launch_bounds needs MinBlocks >= 0 (0: thrust's own launch)");
  static_assert(Block > 0 && Block <= 1024 && Block % 32 == 0,
                "twophase_sph: launch_bounds needs a Block of whole warps, at most 1024 threads");
  static constexpr int min_blocks = MinBlocks;
  static constexpr int block = Block;
};

struct pass_launch_key {};
/// Selects the launch_bounds of a physics' per-particle passes (default: thrust's launch).
template <int MinBlocks = 0, int Block = 256>
struct pass_launch : option<pass_launch_key, launch_bounds<MinBlocks, Block>> {};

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

#if TWOPHASE_SPH_DETAIL_CUDA_COMPILER && THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
/// One thread per selected particle, under the launch bounds (Block, MinBlocks).
template <int Block, int MinBlocks, class F>
__global__ void __launch_bounds__(Block, MinBlocks) pass_kernel(F f, int n) {
  const int i = int(blockIdx.x) * Block + int(threadIdx.x);
  if (i < n) f(i);
}
#define TWOPHASE_SPH_DETAIL_OWN_PASS_KERNEL 1
#else
#define TWOPHASE_SPH_DETAIL_OWN_PASS_KERNEL 0
#endif
}  // namespace detail

/// Runs the per-particle functor `f` (callable as f(int) on the policy's side) on every particle
/// of `s`, with the execution policy `policy` (Space::policy()), launched as `Launch` says (a
/// launch_bounds; the default is thrust's launch).
template <class Launch = launch_bounds<>, class Policy, class F>
void for_each_selected(Policy&& policy, const particle_selection& s, const F& f) {
  if (s.empty()) return;
  const detail::at_selection<F> g{f, s.index, s.first};
#if TWOPHASE_SPH_DETAIL_OWN_PASS_KERNEL
  if constexpr (Launch::min_blocks > 0 &&
                std::is_same_v<std::decay_t<Policy>, std::decay_t<decltype(memory::device::policy())>>) {
    // the default stream, as thrust's par_nosync: queued after the work before it
    constexpr int block = Launch::block;
    detail::pass_kernel<block, Launch::min_blocks><<<(s.count + block - 1) / block, block>>>(g, s.count);
    check_launch("a per-particle pass");
  } else
#endif
  {
    thrust::for_each(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(s.count), g);
  }
}

}  // namespace twophase_sph
