/// \file particle_selection.hpp
/// \brief Which particles a per-particle pass visits: a contiguous range, or a list of indices
///        (the interior or border particles of a decomposed run's overlapped evaluation).
#pragma once

#include "twophase_sph/core/macros.hpp"

#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>

#include <cstdint>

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
}  // namespace detail

/// Runs the per-particle functor `f` (callable as f(int) on the policy's side) on every particle
/// of `s`, with the execution policy `policy` (Space::policy()).
template <class Policy, class F>
void for_each_selected(Policy&& policy, const particle_selection& s, const F& f) {
  if (s.empty()) return;
  thrust::for_each(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(s.count),
                   detail::at_selection<F>{f, s.index, s.first});
}

}  // namespace twophase_sph
