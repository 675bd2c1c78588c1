/// \file cubic_spline.hpp
/// \brief Cubic B-spline (M4, Monaghan & Lattanzio 1985), support 2h:
///        W = σ (1 − 3/2 q² + 3/4 q³) for q < 1, σ/4 (2 − q)³ for 1 ≤ q < 2;
///        σ = 10/(7π h²) in 2D, 1/(π h³) in 3D.
#pragma once

#include "twophase_sph/kernels/kernel_traits.hpp"

namespace twophase_sph::kernels {

/// \tparam Dim 2 or 3.  \tparam Real float or double.
template <int Dim, class Real>
struct cubic_spline {
  static_assert(Dim == 2 || Dim == 3, "twophase_sph: cubic_spline is defined for Dim 2 and 3");
  static constexpr int dim = Dim;
  using real_type = Real;
  static constexpr Real support_factor = Real(2);
  static constexpr const char* name = "cubic_spline";

  TWOPHASE_SPH_INLINE explicit cubic_spline(Real h)
      : h_(h),
        inv_h_(Real(1) / h),
        support_(support_factor * h),
        sigma_(
            (Dim == 2 ? Real(10) / (Real(7) * pi<Real>) : Real(1) / pi<Real>)*detail::inverse_power<Dim>(Real(1) / h)) {
  }

  TWOPHASE_SPH_FORCEINLINE Real h() const { return h_; }
  TWOPHASE_SPH_FORCEINLINE Real support_radius() const { return support_; }

  TWOPHASE_SPH_FORCEINLINE Real w(Real r) const {
    if (r >= support_) return Real(0);
    const Real q = r * inv_h_;
    if (q < Real(1)) return sigma_ * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
    const Real t = Real(2) - q;
    return Real(0.25) * sigma_ * t * t * t;
  }
  TWOPHASE_SPH_FORCEINLINE Real dw_dr(Real r) const { return grad_factor(r) * r; }
  /// (1/r) dW/dr: σ/h² (−3 + 9/4 q) for q < 1, −3/4 σ (2 − q)²/(q h²) for 1 ≤ q < 2.
  TWOPHASE_SPH_FORCEINLINE Real grad_factor(Real r) const {
    if (r >= support_) return Real(0);
    const Real q = r * inv_h_;
    const Real s = sigma_ * inv_h_ * inv_h_;
    if (q < Real(1)) return s * (Real(-3) + Real(2.25) * q);
    const Real t = Real(2) - q;
    return Real(-0.75) * s * t * t / q;
  }
  TWOPHASE_SPH_FORCEINLINE vec<Dim, Real> grad_w(const vec<Dim, Real>& r_ab, Real r) const {
    return r_ab * grad_factor(r);
  }

  Real h_, inv_h_, support_, sigma_;
};

}  // namespace twophase_sph::kernels
