/// \file rowe_richardson_zaki_drag.hpp
/// \brief A drag closure written outside the library (docs/extending.md uses it as the worked
///        example): Richardson & Zaki's hindered settling with the exponent of Rowe (1987),
///          n(Re) = (4.7 + 0.41 Re^0.75) / (1 + 0.175 Re^0.75),   Re = ω_s d / ν,
///        which tends to 4.7 for Stokes grains and to 2.35 for large Reynolds numbers (the
///        library's hindered_settling_drag fixes n = 2.65 instead). In a uniform suspension the
///        sediment then settles through the water with the slip
///          w(α_s) = u_f − u_s = ω_s (1 − α_s)^(n − 1),
///        for which the drag per unit sediment volume γ(α_s)(u_f − u_s) must balance the buoyant
///        weight of the grains less their share of the mixture's pressure gradient:
///          γ(α_s) = (ρ_s − ρ_f) g (1 − α_s) / w(α_s) = (ρ_s − ρ_f) g (1 − α_s)^(2 − n) / ω_s.
#pragma once

#include <twophase_sph/core/closure_arguments.hpp>
#include <twophase_sph/core/macros.hpp>

#include <cmath>
#include <stdexcept>

namespace user {

template <class Real>
struct rowe_richardson_zaki_drag {
  /// What the user chooses (the densities and gravity come from the simulation's context).
  struct params {
    Real omega_s = Real(0.02);           ///< single-grain settling velocity (m/s)
    Real grain_diameter = Real(0.2e-3);  ///< d (m)
    Real nu = Real(1e-6);                ///< kinematic viscosity of the water (m²/s)
    Real alpha_cap = Real(0.6);          ///< α_s used at most in (1 − α_s)^(2 − n)
  };
  static constexpr const char* name = "rowe_richardson_zaki";

  params prm;
  Real n;        ///< Rowe's exponent at the grain Reynolds number
  Real gamma_0;  ///< (ρ_s − ρ_f) g / ω_s (kg/(m³ s))

  rowe_richardson_zaki_drag(const params& p, const twophase_sph::two_phase_context<Real>& c)
      : prm(p), n(rowe_exponent(p)), gamma_0((c.rho_s - c.rho_f0) * c.gravity / p.omega_s) {}

  static Real rowe_exponent(const params& p) {
    const Real re34 = std::pow(p.omega_s * p.grain_diameter / p.nu, Real(0.75));
    return (Real(4.7) + Real(0.41) * re34) / (Real(1) + Real(0.175) * re34);
  }

  /// γ(α_s) in kg/(m³ s), called by the rates pass and the integrator (host and device).
  TWOPHASE_SPH_FORCEINLINE Real gamma(Real alpha_s) const {
    const Real a = alpha_s < Real(0) ? Real(0) : (alpha_s > prm.alpha_cap ? prm.alpha_cap : alpha_s);
    return gamma_0 * std::pow(Real(1) - a, Real(2) - n);
  }
  /// The exponent of the hindered slip this drag produces (the sediment flux reads it).
  TWOPHASE_SPH_FORCEINLINE Real hindrance_exponent() const { return n; }

  /// Optional: called once before the run; throws std::invalid_argument.
  void validate() const {
    if (!(prm.omega_s > Real(0) && prm.grain_diameter > Real(0) && prm.nu > Real(0)))
      throw std::invalid_argument("rowe_richardson_zaki_drag: omega_s, grain_diameter and nu must be positive");
    if (!(gamma_0 > Real(0))) throw std::invalid_argument("rowe_richardson_zaki_drag: needs rho_s > rho_f0");
  }

  /// Not required by the library: the terminal slip u_f − u_s of a uniform suspension.
  Real terminal_slip(Real alpha_s) const { return prm.omega_s * std::pow(Real(1) - alpha_s, n - Real(1)); }
};

}  // namespace user
