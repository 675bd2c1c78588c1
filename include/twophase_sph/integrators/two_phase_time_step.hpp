/// \file two_phase_time_step.hpp
/// \brief The reductions behind the adaptive step of the two-phase model: the largest non-drag
///        acceleration and speed of either phase, the largest mixture sound speed and the
///        largest viscosity of the stress pass, over the fluid particles.
#pragma once

#include "twophase_sph/closures/sediment/mixture_eos.hpp"
#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/particle_view.hpp"

#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

#include <cstdint>

namespace twophase_sph::integrators {

template <class Real>
struct two_phase_step_limits {
  Real acc2 = Real(0), speed2 = Real(0), c_max = Real(0), nu_max = Real(0);
};

template <class Real>
struct combine_two_phase_step_limits {
  TWOPHASE_SPH_HOST_DEVICE two_phase_step_limits<Real> operator()(const two_phase_step_limits<Real>& a,
                                                                  const two_phase_step_limits<Real>& b) const {
    return {a.acc2 > b.acc2 ? a.acc2 : b.acc2, a.speed2 > b.speed2 ? a.speed2 : b.speed2,
            a.c_max > b.c_max ? a.c_max : b.c_max, a.nu_max > b.nu_max ? a.nu_max : b.nu_max};
  }
};

/// Largest non-drag acceleration, speed (either phase), sound speed and stress-pass viscosity.
template <class View, class Real, bool HasStress>
struct particle_two_phase_step_limits {
  View v;
  closures::mixture_tait<Real> eos;
  const std::uint8_t* skip = nullptr;  ///< 1 = leave out (ghosts of a decomposed run); may be null
  TWOPHASE_SPH_HOST_DEVICE two_phase_step_limits<Real> operator()(int i) const {
    if (skip != nullptr && skip[i] != 0) return {};
    if (load<fields::kind>(v, i) != std::uint8_t(fields::particle_kind::fluid)) return {};
    constexpr int Dim = View::dim;
    const Real af = norm2<Dim, Real>(load<fields::acceleration>(v, i));
    const Real as = norm2<Dim, Real>(load<fields::sediment_acceleration>(v, i));
    const Real uf = norm2<Dim, Real>(load<fields::velocity>(v, i));
    const Real us = norm2<Dim, Real>(load<fields::sediment_velocity>(v, i));
    Real nu = Real(0);
    if constexpr (HasStress) nu = load<fields::max_viscosity>(v, i);
    return {af > as ? af : as, uf > us ? uf : us,
            eos.sound_speed(load<fields::density>(v, i), load<fields::sediment_fraction>(v, i)), nu};
  }
};

/// Reduces the two-phase step limits of every fluid particle of view v (size n) with policy,
/// leaving out the particles flagged in `skip` (when not null).
template <bool HasStress, class Real, class Policy, class View>
two_phase_step_limits<Real> reduce_two_phase_step_limits(const Policy& policy, const View& v, int n,
                                                         const closures::mixture_tait<Real>& eos,
                                                         const std::uint8_t* skip = nullptr) {
  return thrust::transform_reduce(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
                                  particle_two_phase_step_limits<View, Real, HasStress>{v, eos, skip},
                                  two_phase_step_limits<Real>{}, combine_two_phase_step_limits<Real>{});
}

}  // namespace twophase_sph::integrators
