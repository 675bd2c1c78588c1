/// \file simulation_diagnostics.hpp
/// \brief Health checks that stop a run on a blow-up (NaN, runaway values, particles leaving the
///        domain) with a diagnostic, and the reductions behind the observables.
#pragma once

#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/particle_view.hpp"
#include "twophase_sph/neighbours/domain.hpp"

#include <thrust/find.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

namespace twophase_sph {

/// Thrown when a run cannot go on; what() names the step, time, particle id and field.
class blow_up_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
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
      if (!(x[d] == x[d]) || x[d] - x[d] != Real(0)) f |= 1;  // NaN or inf
      if (!(u[d] == u[d]) || u[d] - u[d] != Real(0)) f |= 2;
    }
    if (!(norm2<Dim, Real>(u) <= speed_max * speed_max)) f |= 2;
    const Real rho = load<fields::density>(v, i);
    if (!(rho > rho_min && rho < rho_max)) f |= 4;
    if (!(f & 1)) {
      const auto w = box.wrap(x);
      if (!box.contains(w)) f |= 8;
    }
    return f;
  }
};
template <class Flags>
struct is_unhealthy {
  Flags flags;
  TWOPHASE_SPH_HOST_DEVICE bool operator()(int i) const { return flags(i) != 0; }
};
struct bit_or {
  TWOPHASE_SPH_HOST_DEVICE int operator()(int a, int b) const { return a | b; }
};
}  // namespace detail

/// Throws blow_up_error naming the first unhealthy particle: a non-finite position or velocity,
/// a speed above speed_max (weakly-compressible SPH needs |u| well below the sound speed), a
/// density outside (rho_min, rho_max), or a position outside the domain. Particles flagged in
/// `skip` (when not null) are not checked.
template <class Policy, class Set, int Dim, class Real>
void check_health(const Policy& policy, Set& particles, const neighbours::domain<Dim, Real>& box, long step, Real time, Real rho_min,
                  Real rho_max, Real speed_max, const std::uint8_t* skip = nullptr) {
  using view_t = typename Set::view_type;
  const detail::health_flags<view_t, Real> flags{particles.view(), box, rho_min, rho_max, speed_max, skip};
  const thrust::counting_iterator<int> first(0), last(particles.size());
  const int all = thrust::transform_reduce(policy, first, last, flags, 0, detail::bit_or{});
  if (all == 0) return;
  const auto it = thrust::find_if(policy, first, last, detail::is_unhealthy<decltype(flags)>{flags});
  const int i = *it;
  const int f = thrust::transform_reduce(policy, first + i, first + i + 1, flags, 0, detail::bit_or{});
  std::ostringstream os;
  os << "twophase_sph: run stopped at step " << step << ", time " << time << " s: particle id "
     << particles.template component<fields::id>()[i] << " (index " << i << ")";
  auto vecstr = [&](auto tag) {
    using Tag = decltype(tag);
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < Dim; ++d) s << (d ? ", " : "") << particles.template component<Tag>(d)[i];
    s << ")";
    return s.str();
  };
  const Real rho = particles.template component<fields::density>()[i];
  os << " has position " << vecstr(fields::position{}) << ", velocity " << vecstr(fields::velocity{})
     << ", density " << rho << "; problem:";
  if (f & 1) os << " non-finite position;";
  if (f & 2) os << " velocity non-finite or above " << speed_max << " m/s;";
  if (f & 4) os << " density out of range (" << rho_min << ", " << rho_max << ");";
  if (f & 8) os << " left the domain;";
  os << " the last snapshot written before this step is the last good one";
  throw blow_up_error(os.str());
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
}  // namespace detail

template <class Real, class Policy, class View>
fluid_observables<Real> reduce_observables(const Policy& policy, const View& v, int n,
                                          const std::uint8_t* skip = nullptr) {
  return thrust::transform_reduce(policy, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
                                  detail::particle_observables<View, Real>{v, skip}, fluid_observables<Real>{},
                                  detail::combine_observables<Real>{});
}

}  // namespace twophase_sph
