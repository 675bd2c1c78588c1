/// \file wendland_c4.hpp
/// \brief Wendland C4 kernel, support 2h: W = σ (1 − q/2)^6 (1 + 3q + 35/12 q²), q = r/h.
///        σ = 9/(4π h²) in 2D, 495/(256π h³) in 3D (Dehnen & Aly 2012 with H = 2h).
#pragma once

#include "twophase_sph/kernels/kernel_traits.hpp"

namespace twophase_sph::kernels {

/// \tparam Dim 2 or 3.  \tparam Real float or double.
template <int Dim, class Real>
struct wendland_c4 {
  static_assert(Dim == 2 || Dim == 3, "twophase_sph: wendland_c4 is defined for Dim 2 and 3");
  static constexpr int dim = Dim;
  using real_type = Real;
  static constexpr Real support_factor = Real(2);
  static constexpr const char* name = "wendland_c4";

  TWOPHASE_SPH_INLINE explicit wendland_c4(Real h)
      : h_(h),
        inv_h_(Real(1) / h),
        support_(support_factor * h),
        sigma_((Dim == 2 ? Real(9) / (Real(4) * pi<Real>) : Real(495) / (Real(256) * pi<Real>)) *
               detail::inverse_power<Dim>(Real(1) / h)) {}

  TWOPHASE_SPH_FORCEINLINE Real h() const { return h_; }
  TWOPHASE_SPH_FORCEINLINE Real support_radius() const { return support_; }

  TWOPHASE_SPH_FORCEINLINE Real w(Real r) const {
    if (r >= support_) return Real(0);
    const Real q = r * inv_h_;
    const Real t = Real(1) - Real(0.5) * q;
    const Real t2 = t * t;
    return sigma_ * t2 * t2 * t2 * (Real(1) + Real(3) * q + Real(35) / Real(12) * q * q);
  }
  TWOPHASE_SPH_FORCEINLINE Real dw_dr(Real r) const { return grad_factor(r) * r; }
  /// (1/r) dW/dr = −(14/3) σ/h² (1 − q/2)^5 (1 + 5q/2).
  TWOPHASE_SPH_FORCEINLINE Real grad_factor(Real r) const {
    if (r >= support_) return Real(0);
    const Real q = r * inv_h_;
    const Real t = Real(1) - Real(0.5) * q;
    const Real t2 = t * t;
    return Real(-14) / Real(3) * sigma_ * inv_h_ * inv_h_ * t2 * t2 * t * (Real(1) + Real(2.5) * q);
  }
  TWOPHASE_SPH_FORCEINLINE vec<Dim, Real> grad_w(const vec<Dim, Real>& r_ab, Real r) const {
    return r_ab * grad_factor(r);
  }

  Real h_, inv_h_, support_, sigma_;
};

}  // namespace twophase_sph::kernels
