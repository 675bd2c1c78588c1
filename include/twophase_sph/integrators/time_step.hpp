/// \file time_step.hpp
/// \brief Adaptive time step from thrust reductions over the fluid particles:
///   Δt = CFL · min( √(h / max|a|),  h / (max c + max|u|),  [laminar] 0.125 h² / ν ).
/// (Monaghan & Kos 1999 force and acoustic limits; Morris et al. 1997 viscous limit.)
#pragma once

#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/particle_view.hpp"

#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

#include <cstdint>

namespace twophase_sph::integrators {

/// Largest squared acceleration, squared speed and density over the fluid particles.
template <class Real>
struct step_limits {
  Real acc2 = Real(0), speed2 = Real(0), rho_max = Real(0);
};

template <class Real>
struct combine_step_limits {
  TWOPHASE_SPH_HOST_DEVICE step_limits<Real> operator()(const step_limits<Real>& a, const step_limits<Real>& b) const {
    return {a.acc2 > b.acc2 ? a.acc2 : b.acc2, a.speed2 > b.speed2 ? a.speed2 : b.speed2,
            a.rho_max > b.rho_max ? a.rho_max : b.rho_max};
  }
};

template <class View, class Real>
struct particle_step_limits {
  View v;
  const std::uint8_t* skip = nullptr;  ///< 1 = leave out (ghosts of a decomposed run); may be null
  TWOPHASE_SPH_HOST_DEVICE step_limits<Real> operator()(int i) const {
    if (skip != nullptr && skip[i] != 0) return {};
    if (load<fields::kind>(v, i) != std::uint8_t(fields::particle_kind::fluid)) return {};
    constexpr int Dim = View::dim;
    return {norm2<Dim, Real>(load<fields::acceleration>(v, i)), norm2<Dim, Real>(load<fields::velocity>(v, i)),
            load<fields::density>(v, i)};
  }
};

/// Reduces the step limits of every fluid particle of view v (size n) with policy, leaving out
/// the particles flagged in `skip` (when not null).
template <class Real, class Policy, class View>
step_limits<Real> reduce_step_limits(const Policy& policy, const View& v, int n, const std::uint8_t* skip = nullptr) {
  return thrust::transform_reduce(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
                                  particle_step_limits<View, Real>{v, skip}, step_limits<Real>{},
                                  combine_step_limits<Real>{});
}

}  // namespace twophase_sph::integrators
