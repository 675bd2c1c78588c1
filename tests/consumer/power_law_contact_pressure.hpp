/// \file power_law_contact_pressure.hpp
/// \brief A sediment-pressure closure written outside the library: a quadratic contact
///        pressure above the onset of enduring contact,
///          p_s(α_s) = K (α_s − α_c)² for α_s > α_c, 0 below,
///        with the frictional viscosity ν_s = η p_s / (ρ_s max(|S_s|, S_min)), capped at ν_max.
///        The grain density ρ_s comes from the simulation's context.
#pragma once

#include <twophase_sph/core/closure_arguments.hpp>
#include <twophase_sph/core/macros.hpp>

namespace user {

template <class Real>
struct power_law_contact_pressure {
  struct params {
    Real stiffness = Real(2e4);      ///< K (Pa)
    Real alpha_c = Real(0.5);        ///< onset of contact
    Real eta = Real(0.5);            ///< friction coefficient (sin 30°)
    Real strain_floor = Real(1e-4);  ///< S_min (1/s)
    Real nu_max = Real(0.1);         ///< ν_s cap (m²/s)
  };
  static constexpr const char* name = "power_law_contact";
  static constexpr bool enabled = true;             // runs the stress pass, stores p_s and ν_s
  static constexpr bool needs_strain_rate = false;  // p_s depends on α_s only

  params prm;
  Real rho_s;  ///< grain density (kg/m³), from the context

  power_law_contact_pressure(const params& p, const twophase_sph::two_phase_context<Real>& c)
      : prm(p), rho_s(c.rho_s) {}

  TWOPHASE_SPH_FORCEINLINE Real pressure(Real alpha_s, Real /*strain_rate*/) const {
    const Real e = alpha_s - prm.alpha_c;
    return e > Real(0) ? prm.stiffness * e * e : Real(0);
  }
  TWOPHASE_SPH_FORCEINLINE Real viscosity(Real p_s, Real strain_rate) const {
    const Real s = strain_rate > prm.strain_floor ? strain_rate : prm.strain_floor;
    const Real nu = prm.eta * p_s / (rho_s * s);
    return nu < prm.nu_max ? nu : prm.nu_max;
  }
};

}  // namespace user
