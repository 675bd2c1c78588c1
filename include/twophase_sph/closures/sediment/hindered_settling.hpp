/// \file hindered_settling.hpp
/// \brief Interphase drag with hindered settling, and settling velocities from grain size.
///
/// Decision (docs/model.md, open point "drag γ"): the drag on the
/// sediment per unit sediment volume is γ (u_f − u_s) with
///   γ(α_s) = (ρ_s − ρ_f) g (1 − α_s)^(2−n) / ω_s,   n = 2.65,
/// the form for which a uniform suspension in still water settles with the hindered slip
/// w(α_s) = ω_s (1 − α_s)^(n−1): the slip exponent 1.65 of Shi & Yu's 1-D settling law. The
/// relaxation time ρ_s/γ (1e-4 … 1e-2 s for sand) must be resolved or treated semi-analytically:
/// the two-phase integrator integrates the drag exactly over each step (integrators/
/// two_phase_predictor_corrector.hpp), so it does not limit Δt.
///
/// Neutrally buoyant grains (ρ_s = ρ_f) still feel drag, but ω_s = 0 there: set `gamma0`
/// directly (e.g. `stokes_drag_coefficient(d, μ)` = 18 μ/d², the Stokes drag per unit grain
/// volume); γ(α_s) = γ0 (1 − α_s)^(2−n) whichever way γ0 is given.
///
/// The grain and water densities and gravity come from the simulation's context (the drag is
/// built as `hindered_settling_drag(params, two_phase_context)`); the parameters hold only the
/// choices of the drag law. This is a drag closure (core/closure_concepts.hpp, drag_closure).
#pragma once

#include "twophase_sph/core/closure_arguments.hpp"
#include "twophase_sph/core/macros.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace twophase_sph::closures {

template <class Real>
struct hindered_settling_drag {
  struct params {
    Real omega_s = Real(0.02);     ///< single-grain settling velocity (m/s); see settling_velocity_*
    Real n = Real(2.65);           ///< hindrance exponent (Wen & Yu 1966; Shi & Yu's 1.65 = n − 1)
    Real alpha_cap = Real(0.635);  ///< α_s used at most in (1 − α_s)^(2−n) (random close packing)
    /// > 0: the dilute drag coefficient γ0 (kg/(m³ s)) itself, overriding (ρ_s − ρ_f) g / ω_s.
    Real gamma0 = Real(0);
  };
  static constexpr const char* name = "hindered_settling";
  params prm;
  Real rho_s;  ///< grain density (kg/m³), from the context
  Real rho_f;  ///< water reference density (kg/m³), from the context
  Real g;      ///< |gravity| (m/s²), from the context

  hindered_settling_drag(const params& p, const two_phase_context<Real>& c)
      : prm(p), rho_s(c.rho_s), rho_f(c.rho_f0), g(c.gravity) {}

  /// The dilute drag coefficient γ(0) (kg/(m³ s)).
  TWOPHASE_SPH_FORCEINLINE Real gamma_dilute() const {
    return prm.gamma0 > Real(0) ? prm.gamma0 : (rho_s - rho_f) * g / prm.omega_s;
  }
  /// The exponent n of the hindered slip w(α_s) = ω_s (1 − α_s)^(n−1) this drag produces (read
  /// by the sediment flux for the speed of concentration waves).
  TWOPHASE_SPH_FORCEINLINE Real hindrance_exponent() const { return prm.n; }
  /// γ(α_s) in kg/(m³ s).
  TWOPHASE_SPH_FORCEINLINE Real gamma(Real alpha_s) const {
    const Real a = alpha_s < Real(0) ? Real(0) : (alpha_s > prm.alpha_cap ? prm.alpha_cap : alpha_s);
    return gamma_dilute() * std::pow(Real(1) - a, Real(2) - prm.n);
  }
  /// Throws std::invalid_argument naming the parameter out of range.
  void validate() const {
    auto bad = [](const char* w) { throw std::invalid_argument(std::string("twophase_sph: drag parameter ") + w); };
    if (!(rho_s > Real(0) && rho_f > Real(0))) bad("rho_s and rho_f must be positive");
    if (!(prm.n >= Real(1) && prm.n <= Real(6))) bad("n (hindrance exponent) must be in [1, 6]");
    if (!(prm.alpha_cap > Real(0) && prm.alpha_cap < Real(1))) bad("alpha_cap must be in (0, 1)");
    if (!(prm.gamma0 >= Real(0))) bad("gamma0 must be >= 0 (0: from omega_s)");
    if (prm.gamma0 == Real(0) && !(prm.omega_s > Real(0)))
      bad("omega_s must be positive (or give gamma0, e.g. for neutrally buoyant grains)");
    if (prm.gamma0 == Real(0) && !(rho_s > rho_f))
      bad("needs rho_s > rho_f to derive gamma from omega_s; for neutrally buoyant grains set gamma0");
  }
  /// Terminal slip speed |u_f − u_s| of a uniform suspension: ω_s (1 − α_s)^(n−1).
  TWOPHASE_SPH_FORCEINLINE Real terminal_slip(Real alpha_s) const {
    return prm.omega_s * std::pow(Real(1) - alpha_s, prm.n - Real(1));
  }
};

/// Stokes drag per unit grain volume, 18 μ/d² (kg/(m³ s)): γ0 for grains at small Reynolds number.
inline double stokes_drag_coefficient(double d, double mu = 1e-3) {
  if (!(d > 0 && mu > 0)) throw std::invalid_argument("stokes_drag_coefficient: needs d > 0 and mu > 0");
  return 18 * mu / (d * d);
}

/// Settling velocity of one grain (m/s) by Cheng (1997): ω = (ν/d)[(25 + 1.2 d*²)^½ − 5]^1.5,
/// d* = d [(s − 1) g / ν²]^⅓, s = ρ_s/ρ_f. Throws std::invalid_argument for non-positive input.
inline double settling_velocity_cheng(double d, double rho_s, double rho_f = 1000, double nu = 1e-6, double g = 9.81) {
  if (!(d > 0 && rho_s > rho_f && nu > 0 && g > 0))
    throw std::invalid_argument("settling_velocity_cheng: needs d > 0, rho_s > rho_f, nu > 0, g > 0");
  const double s = rho_s / rho_f, ds = d * std::cbrt((s - 1) * g / (nu * nu));
  return nu / d * std::pow(std::sqrt(25 + 1.2 * ds * ds) - 5, 1.5);
}

/// Settling velocity of one grain (m/s) by Zhang Ruijin's formula:
/// ω = [(13.95 ν/d)² + 1.09 (s − 1) g d]^½ − 13.95 ν/d.
inline double settling_velocity_zhang(double d, double rho_s, double rho_f = 1000, double nu = 1e-6, double g = 9.81) {
  if (!(d > 0 && rho_s > rho_f && nu > 0 && g > 0))
    throw std::invalid_argument("settling_velocity_zhang: needs d > 0, rho_s > rho_f, nu > 0, g > 0");
  const double s = rho_s / rho_f, v = 13.95 * nu / d;
  return std::sqrt(v * v + 1.09 * (s - 1) * g * d) - v;
}

}  // namespace twophase_sph::closures
