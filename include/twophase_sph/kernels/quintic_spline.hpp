/// \file quintic_spline.hpp
/// \brief Quintic B-spline (M6, Morris 1997), support 3h:
///        W = σ [(3 − q)^5 − 6 (2 − q)^5 + 15 (1 − q)^5], each bracket only where positive;
///        σ = 7/(478π h²) in 2D, 1/(120π h³) in 3D.
#pragma once

#include "twophase_sph/kernels/kernel_traits.hpp"

namespace twophase_sph::kernels {

/// \tparam Dim 2 or 3.  \tparam Real float or double.
template <int Dim, class Real>
struct quintic_spline {
  static_assert(Dim == 2 || Dim == 3, "twophase_sph: quintic_spline is defined for Dim 2 and 3");
  static constexpr int dim = Dim;
  using real_type = Real;
  static constexpr Real support_factor = Real(3);
  static constexpr const char* name = "quintic_spline";

  TWOPHASE_SPH_INLINE explicit quintic_spline(Real h)
      : h_(h),
        inv_h_(Real(1) / h),
        support_(support_factor * h),
        sigma_((Dim == 2 ? Real(7) / (Real(478) * pi<Real>) : Real(1) / (Real(120) * pi<Real>)) *
               detail::inverse_power<Dim>(Real(1) / h)) {}

  TWOPHASE_SPH_FORCEINLINE Real h() const { return h_; }
  TWOPHASE_SPH_FORCEINLINE Real support_radius() const { return support_; }

  TWOPHASE_SPH_FORCEINLINE Real w(Real r) const {
    if (r >= support_) return Real(0);
    const Real q = r * inv_h_;
    Real s = pow5(Real(3) - q);
    if (q < Real(2)) s -= Real(6) * pow5(Real(2) - q);
    if (q < Real(1)) s += Real(15) * pow5(Real(1) - q);
    return sigma_ * s;
  }
  TWOPHASE_SPH_FORCEINLINE Real dw_dr(Real r) const { return grad_factor(r) * r; }
  /// (1/r) dW/dr; for q < 1 the polynomial −120 + 120 q² − 50 q³ (times σ/h²) avoids 0/0.
  TWOPHASE_SPH_FORCEINLINE Real grad_factor(Real r) const {
    if (r >= support_) return Real(0);
    const Real q = r * inv_h_;
    const Real s = sigma_ * inv_h_ * inv_h_;
    if (q < Real(1)) return s * (Real(-120) + q * q * (Real(120) - Real(50) * q));
    Real d = Real(-5) * pow4(Real(3) - q);
    if (q < Real(2)) d += Real(30) * pow4(Real(2) - q);
    return s * d / q;
  }
  TWOPHASE_SPH_FORCEINLINE vec<Dim, Real> grad_w(const vec<Dim, Real>& r_ab, Real r) const {
    return r_ab * grad_factor(r);
  }

  Real h_, inv_h_, support_, sigma_;

 private:
  TWOPHASE_SPH_FORCEINLINE static Real pow4(Real x) { return (x * x) * (x * x); }
  TWOPHASE_SPH_FORCEINLINE static Real pow5(Real x) { return pow4(x) * x; }
};

}  // namespace twophase_sph::kernels
