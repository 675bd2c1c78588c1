/// \file two_phase_predictor_corrector.hpp
/// \brief The two-phase time integrator: Monaghan's predictor–corrector (the GPUSPH default)
///        for positions, water partial density and sediment volume, with the interphase drag
///        integrated exactly over the step.
///
/// With the non-drag accelerations A_f, A_s frozen over a (half) step, the velocities obey
///   du_f/dt = A_f − k_f (u_f − u_s),  du_s/dt = A_s + k_s (u_f − u_s),
///   k_f = γ α_s/(α_fρ_f),  k_s = γ/ρ_s,  k = k_f + k_s.
/// The mixture velocity U = (k_s u_f + k_f u_s)/k (the mass-weighted mean: k_f/k_s =
/// α_sρ_s/(α_fρ_f)) feels no drag, U ← U + Δt (k_s A_f + k_f A_s)/k, and the slip w = u_f − u_s
/// relaxes exactly: w ← w e^{−kΔt} + (A_f − A_s)(1 − e^{−kΔt})/k. Then u_f = U + (k_f/k) w,
/// u_s = U − (k_s/k) w. This is exact for frozen A (so the drag relaxation time ρ_s/γ does not
/// limit Δt: docs/model.md, "time step"), conserves the mixture momentum of the exchange,
/// and reduces to the explicit update when γ = 0.
///
/// Stages (as integrators/integrators.hpp): predict = save the start state, advance Δt/2 with
/// F^n; correct = the full step from the start state with F^{n+½}; x^{n+1} = x^n + Δt (u_f^n + u_f^{n+1})/2.
/// After each stage α_s = V_s (α_fρ_f)/m_f. Walls keep position and velocities. Velocity
/// components along the axes set in `held_axes` (bit d for axis d; 0 by default) are held at
/// zero: idealised 1-D tests in a periodic column use it (see two_phase_parameters::held_axes).
#pragma once

#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/particle_view.hpp"
#include "twophase_sph/core/vector.hpp"

#include <cmath>
#include <cstdint>

namespace twophase_sph::integrators {

namespace detail {
/// Advances (u_f, u_s) from (uf0, us0) over dt with the accelerations and drag of particle i.
template <class View, class Real, class Drag>
TWOPHASE_SPH_FORCEINLINE void drag_exact_update(const View& v, int i, Real dt, const Drag& drag, Real rho_s,
                                                const vec<View::dim, Real>& uf0, const vec<View::dim, Real>& us0) {
  constexpr int Dim = View::dim;
  const vec<Dim, Real> af = load<fields::acceleration>(v, i);
  const vec<Dim, Real> as = load<fields::sediment_acceleration>(v, i);
  const Real alpha = load<fields::sediment_fraction>(v, i);
  const Real gamma = drag.gamma(alpha);
  const Real kf = gamma * alpha / load<fields::density>(v, i), ks = gamma / rho_s, k = kf + ks;
  if (!(k > Real(0))) {
    store<fields::velocity>(v, i, vec<Dim, Real>(uf0 + af * dt));
    store<fields::sediment_velocity>(v, i, vec<Dim, Real>(us0 + as * dt));
    return;
  }
  const Real phi = -std::expm1(-k * dt) / k;  // (1 − e^{−kΔt})/k, → Δt as k → 0
  const vec<Dim, Real> U = (uf0 * ks + us0 * kf) / k + (af * ks + as * kf) * (dt / k);
  const vec<Dim, Real> w = (uf0 - us0) * (Real(1) - k * phi) + (af - as) * phi;
  store<fields::velocity>(v, i, vec<Dim, Real>(U + w * (kf / k)));
  store<fields::sediment_velocity>(v, i, vec<Dim, Real>(U - w * (ks / k)));
}
template <class View>
TWOPHASE_SPH_FORCEINLINE void hold_axes(const View& v, int i, unsigned mask) {
  if (!mask) return;
  for (int d = 0; d < View::dim; ++d)
    if (mask & (1u << d)) {
      v.template data<fields::velocity>(d)[i] = 0;
      v.template data<fields::sediment_velocity>(d)[i] = 0;
    }
}
template <class View, class Real>
TWOPHASE_SPH_FORCEINLINE void update_fraction(const View& v, int i) {
  ref<fields::sediment_fraction>(v, i) = load<fields::sediment_volume>(v, i) * load<fields::density>(v, i) /
                                         load<fields::mass>(v, i);
}
}  // namespace detail

/// Predictor stage functor. \tparam Drag a drag policy (gamma(α_s)).
template <class View, class Real, class Drag>
struct two_phase_predict {
  View v;
  Real dt;
  Drag drag;
  Real rho_s;
  unsigned held_axes;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const {
    constexpr int Dim = View::dim;
    const vec<Dim, Real> x = load<fields::position>(v, i);
    const vec<Dim, Real> uf = load<fields::velocity>(v, i);
    const vec<Dim, Real> us = load<fields::sediment_velocity>(v, i);
    const Real q = load<fields::density>(v, i), vs = load<fields::sediment_volume>(v, i);
    store<fields::position_start>(v, i, x);
    store<fields::velocity_start>(v, i, uf);
    store<fields::sediment_velocity_start>(v, i, us);
    ref<fields::density_start>(v, i) = q;
    ref<fields::sediment_volume_start>(v, i) = vs;
    const Real half = Real(0.5) * dt;
    ref<fields::density>(v, i) = q + half * load<fields::density_rate>(v, i);
    if (load<fields::kind>(v, i) != std::uint8_t(fields::particle_kind::fluid)) return;
    detail::drag_exact_update(v, i, half, drag, rho_s, uf, us);  // uses α_s, α_fρ_f of step n
    detail::hold_axes(v, i, held_axes);
    ref<fields::sediment_volume>(v, i) = vs + half * load<fields::sediment_volume_rate>(v, i);
    store<fields::position>(v, i, vec<Dim, Real>(x + uf * half));
    detail::update_fraction<View, Real>(v, i);
  }
};

/// Corrector stage functor.
template <class View, class Real, class Drag>
struct two_phase_correct {
  View v;
  Real dt;
  Drag drag;
  Real rho_s;
  unsigned held_axes;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const {
    constexpr int Dim = View::dim;
    const Real q0 = load<fields::density_start>(v, i);
    if (load<fields::kind>(v, i) != std::uint8_t(fields::particle_kind::fluid)) {
      ref<fields::density>(v, i) = q0 + dt * load<fields::density_rate>(v, i);
      return;
    }
    const vec<Dim, Real> uf0 = load<fields::velocity_start>(v, i);
    detail::drag_exact_update(v, i, dt, drag, rho_s, uf0, load<fields::sediment_velocity_start>(v, i));  // k at n+½
    detail::hold_axes(v, i, held_axes);
    const vec<Dim, Real> uf1 = load<fields::velocity>(v, i);
    store<fields::position>(v, i, vec<Dim, Real>(load<fields::position_start>(v, i) + (uf0 + uf1) * (Real(0.5) * dt)));
    ref<fields::density>(v, i) = q0 + dt * load<fields::density_rate>(v, i);
    ref<fields::sediment_volume>(v, i) = load<fields::sediment_volume_start>(v, i) +
                                         dt * load<fields::sediment_volume_rate>(v, i);
    detail::update_fraction<View, Real>(v, i);
  }
};

}  // namespace twophase_sph::integrators
