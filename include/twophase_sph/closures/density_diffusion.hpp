/// \file density_diffusion.hpp
/// \brief Density-diffusion (δ-SPH) policies added to the continuity equation of fluid pairs.
///
/// A policy D provides `struct params`, `name`, `static constexpr bool enabled` and
/// `TWOPHASE_SPH_HOST_DEVICE Real rate(...)`: the contribution of a fluid neighbour b to dρ_a/dt.
/// Both δ-SPH forms use Brookshaw's Laplacian 2 Σ_b V_b (ψ_a − ψ_b) (r_ab·∇W)/r², written with the
/// kernel's grad_factor F = (1/r) dW/dr = (r_ab·∇W)/r², so nothing divides by r, and the pass
/// hands over the volume V_b = m_b/ρ_b it has already formed: no division per pair here.
#pragma once

#include "twophase_sph/core/closure_arguments.hpp"
#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/vector.hpp"

#include <cmath>

namespace twophase_sph::closures {

/// No density diffusion (costs nothing: the pass skips the call at compile time).
template <int Dim, class Real>
struct no_density_diffusion {
  struct params {};
  static constexpr const char* name = "none";
  static constexpr bool enabled = false;
  params prm;
  TWOPHASE_SPH_FORCEINLINE Real rate(const diffusion_pair<Dim, Real>&, Real, Real, const vec<Dim, Real>&, Real) const {
    return Real(0);
  }
};

/// Molteni & Colagrossi (2009): δ h c0 · 2 Σ_b V_b (ρ_a − ρ_b) F_ab.
template <int Dim, class Real>
struct delta_sph_molteni {
  struct params {
    Real delta = Real(0.1);  ///< Molteni & Colagrossi; DualSPHysics default
  };
  static constexpr const char* name = "delta_sph_molteni";
  static constexpr bool enabled = true;
  params prm;
  /// \param h smoothing length, c0 sound speed, gravity and B (Tait) are unused here.
  TWOPHASE_SPH_FORCEINLINE Real rate(const diffusion_pair<Dim, Real>& s, Real h, Real c0, const vec<Dim, Real>&,
                                     Real) const {
    return prm.delta * h * c0 * Real(2) * s.vol_b * (s.rho_a - s.rho_b) * s.grad_factor;
  }
};

/// Fourtakas et al. (2019): the Molteni–Colagrossi term applied to the dynamic density only,
/// ρ − ρ^H, so that a fluid at hydrostatic rest feels no diffusion. The hydrostatic pressure
/// difference is p^H_b − p^H_a = ρ0 g·(x_b − x_a) = −ρ0 g·r_ab (g the gravity vector), so
/// ρ^H_b − ρ^H_a = ρ0 [(1 − ρ0 g·r_ab / B)^(1/ξ) − 1] with B the Tait coefficient.
template <int Dim, class Real>
struct delta_sph_fourtakas {
  struct params {
    Real delta = Real(0.1);
    Real rho0 = Real(1000);
    Real xi = Real(7);
  };
  static constexpr const char* name = "delta_sph_fourtakas";
  static constexpr bool enabled = true;
  params prm;
  TWOPHASE_SPH_FORCEINLINE Real rate(const diffusion_pair<Dim, Real>& s, Real h, Real c0, const vec<Dim, Real>& g,
                                     Real b_tait) const {
    // hydrostatic density of b relative to a: ρ^H_b − ρ^H_a = ρ0 [(1 + x)^(1/ξ) − 1],
    // x = −ρ0 g·r_ab / B. Within a kernel support |x| ≤ 2 h ξ |g| / c0² (about 1e-4 at
    // c0 = 10 √(g H)), so the cubic Taylor polynomial is exact to O(x⁴) and avoids a pow per pair.
    // The coefficients depend on the pass only (the compiler keeps them out of the pair loop).
    const Real e = Real(1) / prm.xi;
    const Real c2 = Real(0.5) * (e - Real(1)), c3 = (e - Real(2)) / Real(3);
    const Real x = dot<Dim, Real>(g, s.r_ab) * (-prm.rho0 / b_tait);
    const Real rho_h_ba = prm.rho0 * e * x * (Real(1) + x * c2 * (Real(1) + x * c3));
    const Real dynamic = (s.rho_a - s.rho_b) + rho_h_ba;  // (ρ_a − ρ^H_a) − (ρ_b − ρ^H_b)
    return prm.delta * h * c0 * Real(2) * s.vol_b * dynamic * s.grad_factor;
  }
};

}  // namespace twophase_sph::closures
