/// \file turbulence.hpp
/// \brief Turbulence policies: none, or the Smagorinsky sub-particle-scale (SPS) model of
///        Dalrymple & Rogers (2006) (Gotoh et al. 2001), the LES closure of WCSPH:
///   τ_ij/ρ = 2 ν_t (S_ij − ⅓ S_kk δ_ij) − ⅔ C_I Δ² |S|² δ_ij,   ν_t = (C_s Δ)² |S|,
///   |S| = √(2 S_ij S_ij), Δ = dx, C_s = 0.12, C_I = 0.0066 (Dalrymple & Rogers 2006),
/// and its force on particle a:  Σ_b m_b (τ_a/ρ_a² + τ_b/ρ_b²)·∇_aW_ab.
///
/// A turbulence closure T is built as `T(params, closure_context)` (the filter width Δ is the
/// context's dx) and provides `name`, `static constexpr bool enabled`, `using extra_fields`, and
/// (when enabled) `stress(const mat<Dim,Real>& grad_u, Real* out)` writing τ/ρ as the packed
/// symmetric components of fields::sps_stress (core/closure_concepts.hpp, sps_turbulence_closure).
#pragma once

#include "twophase_sph/core/closure_arguments.hpp"
#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/vector.hpp"

#include <cmath>

namespace twophase_sph::closures {

/// Index of the packed symmetric component (i, j) (xx, yy, [zz,] xy, [xz, yz]).
template <int Dim>
TWOPHASE_SPH_FORCEINLINE constexpr int symmetric_index(int i, int j) {
  if (i == j) return i;
  if (i > j) {
    const int t = i;
    i = j;
    j = t;
  }
  if constexpr (Dim == 2) {
    return 2;
  } else {
    return i == 0 ? (j == 1 ? 3 : 4) : 5;
  }
}

/// No turbulence model: no field, no pass.
template <int Dim, class Real>
struct no_turbulence {
  struct params {};
  static constexpr const char* name = "none";
  static constexpr bool enabled = false;
  using extra_fields = field_list<>;
  params prm;
  no_turbulence(const params& p, const closure_context<Real>&) : prm(p) {}
};

/// Smagorinsky SPS (see the file comment).
template <int Dim, class Real>
struct smagorinsky_sps {
  struct params {
    Real c_s = Real(0.12);    ///< Smagorinsky constant (Dalrymple & Rogers 2006)
    Real c_i = Real(0.0066);  ///< isotropic (Yoshizawa) constant (Dalrymple & Rogers 2006)
  };
  static constexpr const char* name = "smagorinsky_sps";
  static constexpr bool enabled = true;
  using extra_fields = field_list<fields::sps_stress>;
  params prm;
  Real delta;  ///< filter width Δ: the particle spacing dx of the context
  smagorinsky_sps(const params& p, const closure_context<Real>& c) : prm(p), delta(c.dx) {}

  /// τ/ρ from the velocity gradient G_ij = ∂u_i/∂x_j, packed (see symmetric_index).
  TWOPHASE_SPH_FORCEINLINE void stress(const mat<Dim, Real>& G, Real* out) const {
    Real s2 = Real(0), trace = Real(0);
    for (int i = 0; i < Dim; ++i) {
      trace += G(i, i);
      for (int j = 0; j < Dim; ++j) {
        const Real s = Real(0.5) * (G(i, j) + G(j, i));
        s2 += s * s;
      }
    }
    const Real abs_s = std::sqrt(Real(2) * s2);
    const Real d2 = delta * delta;
    const Real nu_t = prm.c_s * prm.c_s * d2 * abs_s;
    const Real iso = Real(2) / Real(3) * prm.c_i * d2 * abs_s * abs_s;
    for (int i = 0; i < Dim; ++i)
      for (int j = i; j < Dim; ++j) {
        Real t = nu_t * (G(i, j) + G(j, i));
        if (i == j) t -= Real(2) / Real(3) * nu_t * trace + iso;
        out[symmetric_index<Dim>(i, j)] = t;
      }
  }
};

}  // namespace twophase_sph::closures
