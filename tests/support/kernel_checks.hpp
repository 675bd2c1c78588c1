/// \file kernel_checks.hpp
/// \brief The checks every smoothing kernel must pass, shared by tests/unit/kernels/test_*.cpp.
///
/// Tolerances (each named, each derived):
/// - kIntegralTol: ∫W dV by Gauss–Legendre on each polynomial piece of W(r) r^(D−1); the rule is
///   exact for these polynomials, so only double round-off remains (1e-12).
/// - Lattice sums Σ_b V_b W_ab and Σ_b V_b (x_a − x_b) ⊗ ∇_a W_ab on a square/cubic lattice of
///   spacing dx: by the Poisson summation formula their deviations from 1 and −I are exactly the
///   sums of the kernel's Fourier transform (and of its moment) over the non-zero reciprocal
///   lattice vectors 2π m/dx. The test computes that prediction P(M) (|m|∞ ≤ M) by
///   Hankel-transform quadrature and asserts that the measured deviation is within
///   twice the truncation-tail estimate |P(8) − P(4)| plus kQuadratureTol (2 %) of the
///   prediction for the Hankel quadrature, plus round-off N_neighbours × ε.
/// - Σ_b V_b ∇_a W_ab at a lattice point: zero by the lattice's point symmetry, so only
///   round-off remains: N_neighbours × ε × max|∇W| V.
/// - Device vs host: the same formula compiled twice; FMA contraction may differ, so values
///   agree within kDeviceUlps (8) units in the last place relative to the largest value.
#pragma once

#include "catch_compat.hpp"
#include "device_eval.hpp"

#include <twophase_sph/kernels/kernel_traits.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace tps_test {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kIntegralTol = 1e-12;
inline constexpr double kQuadratureTol = 0.02;
inline constexpr double kDeviceUlps = 8;

/// 8-point Gauss–Legendre nodes and weights on [-1, 1].
inline const std::array<double, 8>& gl_nodes() {
  static const std::array<double, 8> x = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                          -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                          0.7966664774136267,  0.9602898564975363};
  return x;
}
inline const std::array<double, 8>& gl_weights() {
  static const std::array<double, 8> w = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                          0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                          0.2223810344533745, 0.1012285362903763};
  return w;
}

/// ∫_a^b f by composite 8-point Gauss–Legendre on `pieces` equal panels.
inline double integrate(const std::function<double(double)>& f, double a, double b, int pieces) {
  double s = 0, h = (b - a) / pieces;
  for (int p = 0; p < pieces; ++p) {
    const double c = a + (p + 0.5) * h;
    for (int i = 0; i < 8; ++i) s += gl_weights()[i] * f(c + 0.5 * h * gl_nodes()[i]);
  }
  return 0.5 * h * s;
}

/// Radial Fourier transform Ŵ(k) of a radial kernel (2D: Hankel J0, 3D: sinc) and dŴ/dk.
template <int Dim, class K>
double fourier(const K& k, double kk, bool derivative) {
  const double R = k.support_radius();
  auto f = [&](double r) {
    const double w = k.w(r);
    if constexpr (Dim == 2) {
      return derivative ? -w * r * std::cyl_bessel_j(1.0, kk * r) * 2 * kPi * r
                        : w * std::cyl_bessel_j(0.0, kk * r) * 2 * kPi * r;
    } else {
      const double x = kk * r;
      if (x < 1e-8) return derivative ? 0.0 : w * 4 * kPi * r * r;
      return derivative ? w * 4 * kPi * r * r * (x * std::cos(x) - std::sin(x)) / (kk * x)
                        : w * 4 * kPi * r * r * std::sin(x) / x;
    }
  };
  return integrate(f, 0, R, 400);
}

/// Lattice points m (integer vectors) with 0 < |m|∞ ≤ M.
template <int Dim>
std::vector<std::array<int, 3>> reciprocal_points(int M) {
  std::vector<std::array<int, 3>> out;
  const int zr = Dim == 3 ? M : 0;
  for (int z = -zr; z <= zr; ++z)
    for (int y = -M; y <= M; ++y)
      for (int x = -M; x <= M; ++x)
        if (x || y || z) out.push_back({x, y, z});
  return out;
}

/// Predicted lattice-sum deviations by Poisson summation over reciprocal vectors with
/// 0 < |m|∞ ≤ M: Σ_m Ŵ(|k_m|) for the partition of unity and, for the moment
/// M_ij = Σ_b V (x_a − x_b)_i ∂_j W, −Σ_m [δ_ij Ŵ + k_i k_j Ŵ'/|k|] (the transform of r_i ∂_j W).
template <int Dim, class K>
void poisson_prediction(const K& k, double dx, int M, double& pu, double moment[3][3]) {
  pu = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) moment[i][j] = 0;
  std::map<int, std::pair<double, double>> cache;  // by |m|²: (Ŵ, dŴ/dk)
  for (auto m : reciprocal_points<Dim>(M)) {
    double kv[3] = {0, 0, 0};
    int m2 = 0;
    for (int d = 0; d < Dim; ++d) kv[d] = 2 * kPi * m[d] / dx, m2 += m[d] * m[d];
    const double kn = 2 * kPi * std::sqrt(double(m2)) / dx;
    auto it = cache.find(m2);
    if (it == cache.end())
      it = cache.emplace(m2, std::make_pair(fourier<Dim>(k, kn, false), fourier<Dim>(k, kn, true))).first;
    const double W = it->second.first, dW = it->second.second;
    pu += W;
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) moment[i][j] -= (i == j ? W : 0.0) + kv[i] * kv[j] * dW / kn;
  }
}

/// Kernel family KF (template K<Dim, Real>) against a reference polynomial ref_w(q) (the kernel
/// without its normalisation σ h^Dim, written independently in the test) and the normalisation.
template <template <int, class> class KF, int Dim>
void check_kernel(const std::function<double(double)>& ref_shape, double ref_sigma, const std::vector<double>& breaks) {
  using K = KF<Dim, double>;
  static_assert(twophase_sph::kernels::check_valid_kernel<K>());
  static_assert(twophase_sph::kernels::check_valid_kernel<KF<Dim, float>>());
  const double h = 0.37;  // deliberately not 1, so h-scaling errors show
  const K k(h);
  const double R = k.support_radius();

  SECTION("integral of W is 1 (exact Gauss quadrature on each polynomial piece)") {
    double total = 0;
    std::vector<double> b = {0.0};
    for (double q : breaks) b.push_back(q * h);
    b.push_back(R);
    for (std::size_t p = 0; p + 1 < b.size(); ++p)
      total += integrate([&](double r) { return k.w(r) * (Dim == 2 ? 2 * kPi * r : 4 * kPi * r * r); }, b[p], b[p + 1],
                         4);
    CHECK_THAT(total, WithinAbs(1.0, kIntegralTol));
  }

  SECTION("agrees with the reference polynomial and its derivative") {
    const double inv = 1.0 / std::pow(h, Dim);
    for (int i = 0; i <= 400; ++i) {
      const double q = (K::support_factor * 1.05) * i / 400.0, r = q * h;
      const double ref = q < K::support_factor ? ref_sigma * inv * ref_shape(q) : 0.0;
      CHECK_THAT(k.w(r), WithinAbs(ref, 1e-13 * ref_sigma * inv * ref_shape(0.0)));
      // derivative by the 5-point centred difference of the reference polynomial, step 1e-3
      // (truncation e⁴/30 |W⁽⁵⁾| and round-off ε|W|/e are both < 1e-9 of max W), away from the
      // breakpoints where the pieces change
      bool near_break = std::abs(q - K::support_factor) < 3e-3;
      for (double qb : breaks) near_break = near_break || std::abs(q - qb) < 3e-3;
      if (q > 3e-3 && q < K::support_factor && !near_break) {
        const double e = 1e-3;
        const double d5 = (-ref_shape(q + 2 * e) + 8 * ref_shape(q + e) - 8 * ref_shape(q - e) + ref_shape(q - 2 * e)) /
                          (12 * e);
        const double dref = ref_sigma * inv * d5 / h;
        CHECK_THAT(k.dw_dr(r), WithinAbs(dref, 1e-9 * ref_sigma * inv * ref_shape(0.0) / h));
      }
    }
  }

  SECTION("compact support, positivity, finite gradient factor at r = 0") {
    CHECK(k.w(R) == 0.0);
    CHECK(k.w(1.5 * R) == 0.0);
    CHECK(k.grad_factor(R) == 0.0);
    CHECK(k.grad_factor(2 * R) == 0.0);
    for (int i = 0; i < 200; ++i) {
      const double r = R * i / 200.0;
      CHECK(k.w(r) > 0.0);
      CHECK(k.dw_dr(r) <= 0.0);
    }
    CHECK(std::isfinite(k.grad_factor(0.0)));
  }

  SECTION("gradient is antisymmetric: grad W(r_ab) = -grad W(r_ba)") {
    twophase_sph::vec<Dim, double> r;
    for (int t = 0; t < 50; ++t) {
      for (int d = 0; d < Dim; ++d) r[d] = R * std::sin(1.7 * t + 2.3 * d) * 0.7;
      const double n = r.norm();
      const auto g1 = k.grad_w(r, n), g2 = k.grad_w(twophase_sph::vec<Dim, double>(-r), n);
      for (int d = 0; d < Dim; ++d) CHECK(g1[d] == -g2[d]);
    }
  }

  for (double h_over_dx : {1.3, 2.0}) {
    DYNAMIC_SECTION("lattice sums at h/dx = " << h_over_dx << " match the Poisson-summation prediction") {
      const double dx = h / h_over_dx, V = std::pow(dx, Dim);
      const int m = int(std::ceil(R / dx)) + 1;
      double pu = 0, grad[3] = {0, 0, 0}, mom[3][3] = {};
      int count = 0;
      const int zr = Dim == 3 ? m : 0;
      for (int z = -zr; z <= zr; ++z)
        for (int y = -m; y <= m; ++y)
          for (int x = -m; x <= m; ++x) {
            twophase_sph::vec<Dim, double> r_ab;  // x_a − x_b with x_a at the origin
            const int c[3] = {x, y, z};
            for (int d = 0; d < Dim; ++d) r_ab[d] = -c[d] * dx;
            const double rn = r_ab.norm();
            if (rn >= R) continue;
            ++count;
            pu += V * k.w(rn);
            const auto g = k.grad_w(r_ab, rn);
            for (int i = 0; i < Dim; ++i) {
              grad[i] += V * g[i];
              for (int j = 0; j < Dim; ++j) mom[i][j] += V * r_ab[i] * g[j];
            }
          }
      // prediction truncated at |m|∞ ≤ 8; |P(8) − P(4)| estimates the truncated tail (the
      // slowest transforms here decay so that the tail falls like 1/M), counted twice.
      double p8 = 0, p4 = 0, m8[3][3], m4[3][3];
      poisson_prediction<Dim>(k, dx, 8, p8, m8);
      poisson_prediction<Dim>(k, dx, 4, p4, m4);
      const double eps = std::numeric_limits<double>::epsilon(), roundoff = count * eps * 4;
      const double pu_tol = 2 * std::abs(p8 - p4) + kQuadratureTol * std::abs(p8) + roundoff;
      INFO("neighbours " << count << ", measured Σ V W − 1 = " << pu - 1 << ", predicted " << p8 << " ± " << pu_tol);
      CHECK(std::abs((pu - 1) - p8) <= pu_tol);
      const double gmax = std::abs(k.grad_factor(0.0)) * R * V;
      for (int i = 0; i < Dim; ++i) CHECK(std::abs(grad[i]) <= count * eps * gmax * 4);
      for (int i = 0; i < Dim; ++i)
        for (int j = 0; j < Dim; ++j) {
          const double dev = mom[i][j] - (i == j ? -1.0 : 0.0);
          const double tol = 2 * std::abs(m8[i][j] - m4[i][j]) + kQuadratureTol * std::abs(m8[i][j]) + roundoff * 10;
          INFO("moment (" << i << "," << j << ") deviation " << dev << ", predicted " << m8[i][j] << " ± " << tol);
          CHECK(std::abs(dev - m8[i][j]) <= tol);
        }
    }
  }
}

/// Device results equal host results: W and grad_factor over a range of r, float and double.
template <template <int, class> class KF, int Dim, class Real>
struct kernel_on_device {
  Real h;
  TWOPHASE_SPH_HOST_DEVICE Real operator()(Real r) const {
    const KF<Dim, Real> k(h);
    return k.w(r) + Real(1e-3) * k.grad_factor(r) * r;  // both functions, one number
  }
};

template <template <int, class> class KF, int Dim, class Real>
void check_kernel_device() {
  const Real h = Real(0.37);
  const kernel_on_device<KF, Dim, Real> f{h};
  std::vector<Real> r(1001);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = Real(KF<Dim, Real>::support_factor) * h * Real(i) / Real(1000);
  const auto dev = device_map<Real>(r, f);
  const Real scale = std::abs(f(Real(0))) + std::abs(KF<Dim, Real>(h).grad_factor(Real(0))) * h;
  for (std::size_t i = 0; i < r.size(); ++i)
    CHECK(std::abs(dev[i] - f(r[i])) <= Real(kDeviceUlps) * std::numeric_limits<Real>::epsilon() * scale);
}

}  // namespace tps_test
