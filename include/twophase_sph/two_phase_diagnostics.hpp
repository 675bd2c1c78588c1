/// \file two_phase_diagnostics.hpp
/// \brief Health check and observables of a two-phase simulation: a blow-up (non-finite value,
///        runaway speed or water density, α_s outside [0, 1), a particle outside the domain)
///        stops the run with the step, time, particle and field.
#pragma once

#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/particle_view.hpp"
#include "twophase_sph/neighbours/domain.hpp"
#include "twophase_sph/simulation_diagnostics.hpp"

#include <thrust/find.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

#include <cmath>
#include <cstdint>
#include <sstream>

namespace twophase_sph {

namespace detail {
template <class Real>
TWOPHASE_SPH_FORCEINLINE bool finite(Real x) {
  return x == x && x - x == Real(0);
}
/// Bit flags: 1 position, 2 water velocity, 4 water density, 8 outside the domain,
/// 16 sediment (velocity or volume non-finite, α_s outside [−alpha_tol, 1)).
template <class View, class Real>
struct two_phase_health_flags {
  View v;
  neighbours::domain<View::dim, Real> box;
  Real rho_min, rho_max, speed_max, alpha_tol;
  const std::uint8_t* skip = nullptr;  ///< 1 = not checked (ghosts of a decomposed run); may be null
  TWOPHASE_SPH_HOST_DEVICE int operator()(int i) const {
    constexpr int Dim = View::dim;
    if (skip != nullptr && skip[i] != 0) return 0;
    int f = 0;
    const auto x = load<fields::position>(v, i);
    const auto u = load<fields::velocity>(v, i);
    const auto us = load<fields::sediment_velocity>(v, i);
    for (int d = 0; d < Dim; ++d) {
      if (!finite(x[d])) f |= 1;
      if (!finite(u[d])) f |= 2;
      if (!finite(us[d])) f |= 16;
    }
    if (!(norm2<Dim, Real>(u) <= speed_max * speed_max)) f |= 2;
    if (!(norm2<Dim, Real>(us) <= speed_max * speed_max)) f |= 16;
    const Real alpha = load<fields::sediment_fraction>(v, i);
    if (!(alpha >= -alpha_tol && alpha < Real(1)) || !finite(load<fields::sediment_volume>(v, i))) f |= 16;
    const Real rho_f = load<fields::density>(v, i) / (Real(1) - alpha);
    if (!(rho_f > rho_min && rho_f < rho_max)) f |= 4;
    if (!(f & 1)) {
      if (!box.contains(box.wrap(x))) f |= 8;
    }
    return f;
  }
};
}  // namespace detail

/// Throws blow_up_error naming the first unhealthy particle (see the file comment).
template <class Policy, class Set, int Dim, class Real>
void check_two_phase_health(const Policy& policy, Set& particles, const neighbours::domain<Dim, Real>& box, long step, Real time,
                            Real rho_min, Real rho_max, Real speed_max, const std::uint8_t* skip = nullptr) {
  using view_t = typename Set::view_type;
  const detail::two_phase_health_flags<view_t, Real> flags{particles.view(), box, rho_min, rho_max, speed_max,
                                                           Real(1e-6), skip};
  const thrust::counting_iterator<int> first(0), last(particles.size());
  const int all = thrust::transform_reduce(policy, first, last, flags, 0, detail::bit_or{});
  if (all == 0) return;
  const int i = *thrust::find_if(policy, first, last, detail::is_unhealthy<decltype(flags)>{flags});
  const int f = thrust::transform_reduce(policy, first + i, first + i + 1, flags, 0, detail::bit_or{});
  auto vecstr = [&](auto tag) {
    using Tag = decltype(tag);
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < Dim; ++d) s << (d ? ", " : "") << particles.template component<Tag>(d)[i];
    s << ")";
    return s.str();
  };
  const Real q = particles.template component<fields::density>()[i];
  const Real alpha = particles.template component<fields::sediment_fraction>()[i];
  std::ostringstream os;
  os << "twophase_sph: run stopped at step " << step << ", time " << time << " s: particle id "
     << particles.template component<fields::id>()[i] << " (index " << i << ") has position "
     << vecstr(fields::position{}) << ", water velocity " << vecstr(fields::velocity{}) << ", sediment velocity "
     << vecstr(fields::sediment_velocity{}) << ", water partial density " << q << ", sediment fraction " << alpha
     << "; problem:";
  if (f & 1) os << " non-finite position;";
  if (f & 2) os << " water velocity non-finite or above " << speed_max << " m/s;";
  if (f & 4) os << " water density " << q / (Real(1) - alpha) << " out of range (" << rho_min << ", " << rho_max << ");";
  if (f & 8) os << " left the domain;";
  if (f & 16) os << " sediment velocity or volume non-finite, sediment speed above " << speed_max
                 << " m/s, or sediment fraction outside [0, 1);";
  os << " the last snapshot written before this step is the last good one";
  throw blow_up_error(os.str());
}

/// Sums and extremes over the fluid particles of a two-phase simulation (double sums).
struct two_phase_observables {
  double water_mass = 0;       ///< Σ m_f
  double sediment_volume = 0;  ///< Σ V_s (m³, or m² in 2D)
  double volume = 0;           ///< Σ V = Σ m_f/(α_fρ_f)
  double kinetic_energy = 0;   ///< Σ ½ (m_f |u_f|² + ρ_s V_s |u_s|²)
  double max_speed = 0;        ///< largest |u_f|
  double max_sediment_speed = 0;
  double alpha_min = 1e30, alpha_max = -1e30;
  double top = -1e30;          ///< largest height of a fluid particle
  long count = 0;
};

namespace detail {
template <class View, class Real>
struct particle_two_phase_observables {
  View v;
  Real rho_s;
  const std::uint8_t* skip = nullptr;
  TWOPHASE_SPH_HOST_DEVICE two_phase_observables operator()(int i) const {
    constexpr int Dim = View::dim;
    two_phase_observables o;
    if (skip != nullptr && skip[i] != 0) return o;
    if (load<fields::kind>(v, i) != std::uint8_t(fields::particle_kind::fluid)) return o;
    const double m = load<fields::mass>(v, i), vs = load<fields::sediment_volume>(v, i);
    const double uf2 = norm2<Dim, Real>(load<fields::velocity>(v, i));
    const double us2 = norm2<Dim, Real>(load<fields::sediment_velocity>(v, i));
    const double alpha = load<fields::sediment_fraction>(v, i);
    o.water_mass = m;
    o.sediment_volume = vs;
    o.volume = m / double(load<fields::density>(v, i));
    o.kinetic_energy = 0.5 * (m * uf2 + double(rho_s) * vs * us2);
    o.max_speed = std::sqrt(uf2);
    o.max_sediment_speed = std::sqrt(us2);
    o.alpha_min = o.alpha_max = alpha;
    o.top = load<fields::position>(v, i)[Dim - 1];
    o.count = 1;
    return o;
  }
};
struct combine_two_phase_observables {
  TWOPHASE_SPH_HOST_DEVICE two_phase_observables operator()(const two_phase_observables& a,
                                                            const two_phase_observables& b) const {
    two_phase_observables o;
    o.water_mass = a.water_mass + b.water_mass;
    o.sediment_volume = a.sediment_volume + b.sediment_volume;
    o.volume = a.volume + b.volume;
    o.kinetic_energy = a.kinetic_energy + b.kinetic_energy;
    o.max_speed = a.max_speed > b.max_speed ? a.max_speed : b.max_speed;
    o.max_sediment_speed = a.max_sediment_speed > b.max_sediment_speed ? a.max_sediment_speed : b.max_sediment_speed;
    o.alpha_min = a.alpha_min < b.alpha_min ? a.alpha_min : b.alpha_min;
    o.alpha_max = a.alpha_max > b.alpha_max ? a.alpha_max : b.alpha_max;
    o.top = a.top > b.top ? a.top : b.top;
    o.count = a.count + b.count;
    return o;
  }
};
}  // namespace detail

template <class Real, class Policy, class View>
two_phase_observables reduce_two_phase_observables(const Policy& policy, const View& v, int n, Real rho_s,
                                                   const std::uint8_t* skip = nullptr) {
  return thrust::transform_reduce(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
                                  detail::particle_two_phase_observables<View, Real>{v, rho_s, skip},
                                  two_phase_observables{}, detail::combine_two_phase_observables{});
}

}  // namespace twophase_sph
