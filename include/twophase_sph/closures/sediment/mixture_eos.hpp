/// \file mixture_eos.hpp
/// \brief The mixture equation of state of Shi, Yu & Dalrymple (2017) (their SPHERIC talk's "novel EOS"):
///   ρ* = α_fρ_f + α_s ρ_f0,   p = (ρ_f0 c0² / ξ) · (ρ*/(α_fρ_f)) · [(ρ*/ρ_f0)^ξ − 1],  ξ = 7.
/// Sediment is incompressible, so only the water in a particle can be compressed; at rest with
/// uncompressed water (α_fρ_f = (1 − α_s) ρ_f0) ρ* = ρ_f0 and p = 0 whatever α_s, and with no
/// sediment (α_s = 0) it is Tait's equation.
#pragma once

#include "twophase_sph/core/macros.hpp"

#include <cmath>

namespace twophase_sph::closures {

/// \tparam Real float or double.
template <class Real>
struct mixture_tait {
  struct params {
    Real rho_f0 = Real(1000);  ///< water reference density (kg/m³), Shi & Yu's value
    Real c0 = Real(20);        ///< numerical sound speed (m/s): ≥ 10 max|u| and ≥ 10 √(gH)
    Real xi = Real(7);         ///< Shi & Yu's exponent
  };
  static constexpr const char* name = "mixture_tait";
  params prm;
  Real b;           ///< ρ_f0 c0² / ξ
  Real inv_rho_f0;  ///< 1/ρ_f0 (the pair loop multiplies instead of dividing)
  TWOPHASE_SPH_INLINE explicit mixture_tait(const params& p)
      : prm(p), b(p.rho_f0 * p.c0 * p.c0 / p.xi), inv_rho_f0(Real(1) / p.rho_f0) {}

  /// Pressure (Pa) from the water partial density α_fρ_f (kg/m³) and the sediment fraction α_s.
  TWOPHASE_SPH_FORCEINLINE Real pressure(Real water_partial_density, Real alpha_s) const {
    const Real rho_star = water_partial_density + alpha_s * prm.rho_f0;
    const Real r = rho_star * inv_rho_f0;
    Real rx;
    if (prm.xi == Real(7)) {
      const Real r2 = r * r;
      rx = r2 * r2 * r2 * r;
    } else {
      rx = std::pow(r, prm.xi);
    }
    return b * (rho_star / water_partial_density) * (rx - Real(1));
  }
  /// Sound speed bound for the time step: c0 (ρ*/ρ_f0)^((ξ−1)/2). (At rest the mixture's bulk
  /// modulus is ρ_f0 c0² whatever α_s, and its density ρ_m ≥ ρ_f0 for sediment heavier than
  /// water, so its true sound speed is at most c0.)
  TWOPHASE_SPH_FORCEINLINE Real sound_speed(Real water_partial_density, Real alpha_s) const {
    const Real r = (water_partial_density + alpha_s * prm.rho_f0) * inv_rho_f0;
    return prm.c0 * (prm.xi == Real(7) ? r * r * r : std::pow(r, (prm.xi - Real(1)) / Real(2)));
  }
  /// The water partial density α_fρ_f for which pressure(α_fρ_f, α_s) = p (host; Newton on the
  /// intrinsic water density, for p > −ρ_f0 c0²/ξ). Used to set up hydrostatic initial states.
  double water_partial_density(double p, double alpha_s) const {
    const double rho0 = prm.rho_f0, bb = double(prm.rho_f0) * prm.c0 * prm.c0 / prm.xi, xi = prm.xi;
    const double af = 1.0 - alpha_s;
    auto eos = [&](double q) {  // the pressure formula above, in double
      const double rs = q + alpha_s * rho0;
      return bb * (rs / q) * (std::pow(rs / rho0, xi) - 1.0);
    };
    double rho_f = rho0;  // intrinsic water density
    for (int it = 0; it < 100; ++it) {
      const double q = af * rho_f, dq = 1e-6 * q;
      const double dfdq = (eos(q + dq) - eos(q - dq)) / (2 * dq);
      const double step = (eos(q) - p) / (dfdq * af);
      rho_f -= step;
      if (std::abs(step) < 1e-12 * rho0) break;
    }
    return af * rho_f;
  }
};

}  // namespace twophase_sph::closures
