/// \file kernel_traits.hpp
/// \brief What a smoothing kernel must provide, checked with a concept and readable messages.
///
/// A kernel is a small, trivially copyable value type `K<Dim, Real>` built from the smoothing
/// length h (it caches 1/h and the normalisation) that provides, all TWOPHASE_SPH_HOST_DEVICE:
/// - `static constexpr int dim`, `using real_type`, `static constexpr Real support_factor`
///   (support radius in units of h) and `static constexpr const char* name`;
/// - `explicit K(Real h)`, `Real h() const`, `Real support_radius() const`;
/// - `Real w(Real r) const`: W(r, h), normalised so that ∫ W dV = 1 in Dim dimensions;
/// - `Real dw_dr(Real r) const`: dW/dr;
/// - `Real grad_factor(Real r) const`: (1/r) dW/dr, finite at r = 0, so that
///   ∇_a W_ab = grad_factor(r_ab) · (x_a − x_b);
/// - `vec<Dim, Real> grad_w(const vec<Dim, Real>& r_ab, Real r) const`.
#pragma once

#include "twophase_sph/core/closure_concepts.hpp"
#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/vector.hpp"

namespace twophase_sph::kernels {

/// The concept every smoothing kernel satisfies (see the file comment; core/closure_concepts.hpp).
using twophase_sph::smoothing_kernel;

/// A family of kernels: a class template K<int Dim, class Real>, wrapped as a type so that it can
/// be passed around as an option value. `kernel_family<K>::type<Dim, Real>` is K<Dim, Real>.
template <template <int, class> class K>
struct kernel_family {
  template <int Dim, class Real>
  using type = K<Dim, Real>;
};

/// Static checks with precise messages, one per requirement; call as `check_valid_kernel<K>()`.
template <class K>
constexpr bool check_valid_kernel() {
  return check_kernel<K>();
}

/// The value of π in precision Real.
template <class Real>
inline constexpr Real pi = Real(3.14159265358979323846264338327950288L);

namespace detail {
/// h^-Dim.
template <int Dim, class Real>
TWOPHASE_SPH_FORCEINLINE constexpr Real inverse_power(Real inv_h) {
  return Dim == 2 ? inv_h * inv_h : inv_h * inv_h * inv_h;
}
}  // namespace detail

}  // namespace twophase_sph::kernels
