/// \file tait.hpp
/// \brief Tait equation of state (Batchelor 1967; Monaghan 1994): p = B [(ρ/ρ0)^ξ − 1],
///        B = c0² ρ0 / ξ, with ξ = 7 for water and c0 the numerical sound speed of the scene
///        (typically 10 × the largest expected flow speed, so density varies by about 1 %).
#pragma once

#include "twophase_sph/core/macros.hpp"

#include <cmath>

namespace twophase_sph::closures {

/// \tparam Real float or double.
template <class Real>
struct tait {
  /// Parameters: reference density ρ0 (kg/m³), numerical sound speed c0 (m/s), exponent ξ.
  struct params {
    Real rho0 = Real(1000);  ///< water (kg/m³)
    Real c0 = Real(20);      ///< set from the scene: c0 ≥ 10 max|u|
    Real xi = Real(7);       ///< Batchelor's exponent for water
  };
  static constexpr const char* name = "tait";

  params prm;
  Real b;         ///< B = c0² ρ0 / ξ
  Real inv_rho0;  ///< 1/ρ0 (the pair loop multiplies instead of dividing)

  TWOPHASE_SPH_INLINE explicit tait(const params& p)
      : prm(p), b(p.c0 * p.c0 * p.rho0 / p.xi), inv_rho0(Real(1) / p.rho0) {}

  /// (ρ/ρ0)^ξ, by repeated multiplication when ξ = 7 (the usual case).
  TWOPHASE_SPH_FORCEINLINE Real ratio_pow(Real rho) const {
    const Real r = rho * inv_rho0;
    if (prm.xi == Real(7)) {
      const Real r2 = r * r;
      return r2 * r2 * r2 * r;
    }
    return std::pow(r, prm.xi);
  }
  /// Pressure p(ρ) in Pa.
  TWOPHASE_SPH_FORCEINLINE Real pressure(Real rho) const { return b * (ratio_pow(rho) - Real(1)); }
  /// Sound speed c(ρ) = c0 (ρ/ρ0)^((ξ−1)/2) (a cube when ξ = 7: no pow in the pair loop).
  TWOPHASE_SPH_FORCEINLINE Real sound_speed(Real rho) const {
    const Real r = rho * inv_rho0;
    if (prm.xi == Real(7)) return prm.c0 * r * r * r;
    return prm.c0 * std::pow(r, Real(0.5) * (prm.xi - Real(1)));
  }
  /// Inverse: ρ(p) = ρ0 (1 + p/B)^(1/ξ) (used for the hydrostatic initial state).
  TWOPHASE_SPH_FORCEINLINE Real density(Real p) const { return prm.rho0 * std::pow(Real(1) + p / b, Real(1) / prm.xi); }
};

}  // namespace twophase_sph::closures
