/// \file diagnostics.hpp
/// \brief Health checks that stop a run on a blow-up (non-finite value, runaway speed or
///        density, α_s outside [0, 1), a particle outside the domain) with a diagnostic naming
///        the step, time, particle and field, and the reductions behind the observables, for
///        both physics. The pattern is shared: a per-particle functor gives bit flags (health) or
///        a summary (observables), one thrust reduction combines them.
#pragma once

#include "twophase_sph/core/errors.hpp"
#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/particle_view.hpp"
#include "twophase_sph/neighbours/domain.hpp"

#include <thrust/find.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

namespace twophase_sph {

namespace detail {
template <class Real>
TWOPHASE_SPH_FORCEINLINE bool finite(Real x) {
  return x == x && x - x == Real(0);
}
template <class Flags>
struct is_unhealthy {
  Flags flags;
  TWOPHASE_SPH_HOST_DEVICE bool operator()(int i) const { return flags(i) != 0; }
};
struct bit_or {
  TWOPHASE_SPH_HOST_DEVICE int operator()(int a, int b) const { return a | b; }
};

/// Bit flags of what is wrong with particle i: 1 position, 2 velocity, 4 density (non-finite or
/// out of range), 8 outside the domain.
template <class View, class Real>
struct health_flags {
  View v;
  neighbours::domain<View::dim, Real> box;
  Real rho_min, rho_max, speed_max;
  const std::uint8_t* skip = nullptr;  ///< 1 = not checked (ghosts of a decomposed run); may be null
  TWOPHASE_SPH_HOST_DEVICE int operator()(int i) const {
    constexpr int Dim = View::dim;
    if (skip != nullptr && skip[i] != 0) return 0;
    int f = 0;
    const auto x = load<fields::position>(v, i);
    const auto u = load<fields::velocity>(v, i);
    for (int d = 0; d < Dim; ++d) {
      if (!finite(x[d])) f |= 1;
      if (!finite(u[d])) f |= 2;
    }
    if (!(norm2<Dim, Real>(u) <= speed_max * speed_max)) f |= 2;
    const Real rho = load<fields::density>(v, i);
    if (!(rho > rho_min && rho < rho_max)) f |= 4;
    if (!(f & 1)) {
      if (!box.contains(box.wrap(x))) f |= 8;
    }
    return f;
  }
};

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

/// "(x, y[, z])": vector field Tag of particle i of a particle_set.
template <class Tag, class Set>
std::string vector_string(const Set& particles, int i) {
  std::ostringstream s;
  s << "(";
  for (int d = 0; d < Set::dim; ++d) s << (d ? ", " : "") << particles.template component<Tag>(d)[i];
  s << ")";
  return s.str();
}

/// The shared half of a health check: returns when `flags` (a functor of the particle index
/// giving bit flags, 0 = healthy) is 0 everywhere; otherwise throws blow_up_error naming the
/// step, time, id and index of the first unhealthy particle, then what `describe(os, i, f)`
/// writes about particle i with flags f.
template <class Policy, class Set, class Flags, class Time, class Describe>
void stop_on_unhealthy(const Policy& policy, const Set& particles, const Flags& flags, long step, Time time,
                       Describe&& describe) {
  const thrust::counting_iterator<int> first(0), last(particles.size());
  const int all = thrust::transform_reduce(policy, first, last, flags, 0, bit_or{});
  if (all == 0) return;
  const int i = *thrust::find_if(policy, first, last, is_unhealthy<Flags>{flags});
  const int f = thrust::transform_reduce(policy, first + i, first + i + 1, flags, 0, bit_or{});
  std::ostringstream os;
  os << "twophase_sph: run stopped at step " << step << ", time " << time << " s: particle id "
     << particles.template component<fields::id>()[i] << " (index " << i << ")";
  describe(os, i, f);
  os << " the last snapshot written before this step is the last good one";
  throw blow_up_error(os.str());
}

/// Reduces `per_particle(i)` over particles [0, n) with `combine`, from `init`.
template <class Policy, class PerParticle, class Result, class Combine>
Result reduce_particles(const Policy& policy, int n, const PerParticle& per_particle, Result init, Combine combine) {
  return thrust::transform_reduce(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
                                  per_particle, init, combine);
}
}  // namespace detail

/// Throws blow_up_error naming the first unhealthy particle: a non-finite position or velocity,
/// a speed above speed_max (weakly-compressible SPH needs |u| well below the sound speed), a
/// density outside (rho_min, rho_max), or a position outside the domain. Particles flagged in
/// `skip` (when not null) are not checked.
template <class Policy, class Set, int Dim, class Real>
void check_health(const Policy& policy, const Set& particles, const neighbours::domain<Dim, Real>& box, long step,
                  Real time, Real rho_min, Real rho_max, Real speed_max, const std::uint8_t* skip = nullptr) {
  const detail::health_flags<typename Set::const_view_type, Real> flags{particles.view(), box,       rho_min,
                                                                        rho_max,          speed_max, skip};
  detail::stop_on_unhealthy(policy, particles, flags, step, time, [&](std::ostream& os, int i, int f) {
    os << " has position " << detail::vector_string<fields::position>(particles, i) << ", velocity "
       << detail::vector_string<fields::velocity>(particles, i) << ", density "
       << Real(particles.template component<fields::density>()[i]) << "; problem:";
    if (f & 1) os << " non-finite position;";
    if (f & 2) os << " velocity non-finite or above " << speed_max << " m/s;";
    if (f & 4) os << " density out of range (" << rho_min << ", " << rho_max << ");";
    if (f & 8) os << " left the domain;";
  });
}

/// The same for a two-phase set: also the sediment velocity, volume and fraction (α_s in
/// [0, 1) within 1e-6), and the water density ρ_f = α_fρ_f/(1 − α_s) in (rho_min, rho_max).
template <class Policy, class Set, int Dim, class Real>
void check_two_phase_health(const Policy& policy, const Set& particles, const neighbours::domain<Dim, Real>& box,
                            long step, Real time, Real rho_min, Real rho_max, Real speed_max,
                            const std::uint8_t* skip = nullptr) {
  const detail::two_phase_health_flags<typename Set::const_view_type, Real> flags{
      particles.view(), box, rho_min, rho_max, speed_max, Real(1e-6), skip};
  detail::stop_on_unhealthy(policy, particles, flags, step, time, [&](std::ostream& os, int i, int f) {
    const Real q = particles.template component<fields::density>()[i];
    const Real alpha = particles.template component<fields::sediment_fraction>()[i];
    os << " has position " << detail::vector_string<fields::position>(particles, i) << ", water velocity "
       << detail::vector_string<fields::velocity>(particles, i) << ", sediment velocity "
       << detail::vector_string<fields::sediment_velocity>(particles, i) << ", water partial density " << q
       << ", sediment fraction " << alpha << "; problem:";
    if (f & 1) os << " non-finite position;";
    if (f & 2) os << " water velocity non-finite or above " << speed_max << " m/s;";
    if (f & 4)
      os << " water density " << q / (Real(1) - alpha) << " out of range (" << rho_min << ", " << rho_max << ");";
    if (f & 8) os << " left the domain;";
    if (f & 16)
      os << " sediment velocity or volume non-finite, sediment speed above " << speed_max
         << " m/s, or sediment fraction outside [0, 1);";
  });
}

/// Sums and extremes over the fluid particles.
template <class Real>
struct fluid_observables {
  Real mass = Real(0);            ///< Σ m (kg, or kg/m in 2D)
  Real kinetic_energy = Real(0);  ///< Σ ½ m |u|²
  Real front = Real(-1e30);       ///< largest x (first axis) of a fluid particle
  Real top = Real(-1e30);         ///< largest height (last axis) of a fluid particle
  Real max_speed = Real(0);
  long count = 0;
};

/// Sums and extremes over the fluid particles of a two-phase simulation (double sums).
struct two_phase_observables {
  double water_mass = 0;       ///< Σ m_f
  double sediment_volume = 0;  ///< Σ V_s (m³, or m² in 2D)
  double volume = 0;           ///< Σ V = Σ m_f/(α_fρ_f)
  double kinetic_energy = 0;   ///< Σ ½ (m_f |u_f|² + ρ_s V_s |u_s|²)
  double max_speed = 0;        ///< largest |u_f|
  double max_sediment_speed = 0;
  double alpha_min = 1e30, alpha_max = -1e30;
  double top = -1e30;  ///< largest height of a fluid particle
  long count = 0;
};

namespace detail {
template <class View, class Real>
struct particle_observables {
  View v;
  const std::uint8_t* skip = nullptr;
  TWOPHASE_SPH_HOST_DEVICE fluid_observables<Real> operator()(int i) const {
    constexpr int Dim = View::dim;
    fluid_observables<Real> o;
    if (skip != nullptr && skip[i] != 0) return o;
    if (load<fields::kind>(v, i) != std::uint8_t(fields::particle_kind::fluid)) return o;
    const Real m = load<fields::mass>(v, i);
    const auto x = load<fields::position>(v, i);
    const Real u2 = norm2<Dim, Real>(load<fields::velocity>(v, i));
    o.mass = m;
    o.kinetic_energy = Real(0.5) * m * u2;
    o.front = x[0];
    o.top = x[Dim - 1];
    o.max_speed = std::sqrt(u2);
    o.count = 1;
    return o;
  }
};
template <class Real>
struct combine_observables {
  TWOPHASE_SPH_HOST_DEVICE fluid_observables<Real> operator()(const fluid_observables<Real>& a,
                                                              const fluid_observables<Real>& b) const {
    fluid_observables<Real> o;
    o.mass = a.mass + b.mass;
    o.kinetic_energy = a.kinetic_energy + b.kinetic_energy;
    o.front = a.front > b.front ? a.front : b.front;
    o.top = a.top > b.top ? a.top : b.top;
    o.max_speed = a.max_speed > b.max_speed ? a.max_speed : b.max_speed;
    o.count = a.count + b.count;
    return o;
  }
};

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

/// Mass, kinetic energy, front, top and largest speed of the fluid particles of view v (size n),
/// leaving out the particles flagged in `skip` (when not null).
template <class Real, class Policy, class View>
fluid_observables<Real> reduce_observables(const Policy& policy, const View& v, int n,
                                           const std::uint8_t* skip = nullptr) {
  return detail::reduce_particles(policy, n, detail::particle_observables<View, Real>{v, skip},
                                  fluid_observables<Real>{}, detail::combine_observables<Real>{});
}

/// The two-phase observables (two_phase_observables) of view v (size n).
template <class Real, class Policy, class View>
two_phase_observables reduce_two_phase_observables(const Policy& policy, const View& v, int n, Real rho_s,
                                                   const std::uint8_t* skip = nullptr) {
  return detail::reduce_particles(policy, n, detail::particle_two_phase_observables<View, Real>{v, rho_s, skip},
                                  two_phase_observables{}, detail::combine_two_phase_observables{});
}

}  // namespace twophase_sph
