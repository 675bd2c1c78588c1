/// \file settling_characteristics.hpp
/// \brief Exact smooth solution of the 1-D hindered-settling test by the method of
///        characteristics, for three transport laws: the reference the settling-column test,
///        example and accuracy benchmark compare with.
///
/// Variables are nondimensional: ζ = z/L, τ = ω_s t/L with L = 0.4 m and ω_s the single-grain
/// settling velocity; the only parameters are the peak fraction A and the slip exponent m
/// (m = n − 1 = 1.65, n = 2.65 the hindrance exponent of closures/sediment/hindered_settling.hpp).
/// Multiply ζ by L and τ by L/ω_s for dimensional numbers.
///
/// Initial profile: a cosine bump between z = 0.1 m and 0.5 m with peak A at z = 0.3 m,
///   α0(ζ) = (A/2) [1 − cos(2π(ζ − 1/4))]   for 1/4 ≤ ζ ≤ 5/4,   0 elsewhere.
///
/// The three transport laws (sediment settles towards −ζ; each is α_t + λ(α) α_ζ = 0 while the
/// solution is smooth, so α is constant along the characteristics dζ/dτ = λ(α)):
///   form A (Shi & Yu's law, quasi-linear):  α_t − (1−α)^m α_ζ = 0,
///           λ(α) = −(1−α)^m. Sediment advected by the hindered slip u_s = −(1−α)^m (water
///           at rest) without the α ∂_ζ u_s term of (α u_s)_ζ; its conservative completion −[1 − (1−α)^(m+1)]/(m+1) is not of
///           the form α·velocity, so it differs from B and C once shocks form.
///   form B (water at rest):  α_t + [−α(1−α)^m]_ζ = 0,  λ = F'(α) = −(1−α)^(m−1) (1 − (m+1)α).
///           The grains move with the full slip, u_s = −(1−α)^m, and u_f = 0: the water the
///           grains displace is not pushed upwards, so the mixture volume flux is not zero.
///   form C (Kynch, zero net volume flux):  α_t + [−α(1−α)^(m+1)]_ζ = 0,
///           λ = −(1−α)^m (1 − (m+2)α).
///
/// Why a mass-conserving two-phase model with resolved water back-flow in a closed column solves
/// form C: with sediment velocity u_s, water velocity u_f and both phases incompressible,
///   α_t + (α u_s)_ζ = 0,   (1−α)_t + ((1−α) u_f)_ζ = 0.
/// Adding them gives ∂_ζ q = 0 for the mixture volume flux q = α u_s + (1−α) u_f, so q does not
/// depend on ζ; a closed column (impermeable bed, no inflow at the top) has q = 0 at its walls and
/// hence everywhere. The drag balance fixes the slip u_s − u_f = −(1−α)^m (the terminal slip of
/// hindered_settling_drag, once the grains' relaxation time is short against τ), so q = 0 gives
/// u_f = −α (u_s − u_f) (the water flows up) and u_s = (1−α)(u_s − u_f) = −(1−α)^(m+1): the
/// sediment flux α u_s = −α(1−α)^(m+1) is Kynch's, i.e. form C (Richardson–Zaki settling speed
/// ω_s (1−α)^n with n = m + 1). Forms A and B are what one gets by dropping the water back-flow
/// (B) or the divergence of the sediment velocity (A).
///
/// For smooth solutions all three forms conserve ∫α dζ (each is a conservation law with flux
/// F(0) = 0 outside the bump); they differ in the characteristic speeds, hence in peak position
/// and breaking time. α = 0 travels at λ(0) = −1 in every form, so the support of the bump at
/// time τ is [1/4 − τ, 5/4 − τ], and its lower edge reaches the bed ζ = 0 at τ = 1/4.
///
/// Cross-checked against the independent Python reference tests/data/settling_1d_reference.py
/// in tests/unit/closures/test_settling_characteristics.cpp.
#pragma once

#include <cmath>
#include <limits>
#include <stdexcept>

namespace twophase_sph::reference {

/// The three 1-D transport laws (see the file comment).
enum class settling_form { A, B, C };

/// Slip exponent m = n − 1 of Shi & Yu's settling law (n = 2.65).
inline constexpr double settling_default_m = 1.65;
/// Nondimensional lower edge, peak and upper edge of the initial bump (z = 0.1, 0.3, 0.5 m over L = 0.4 m).
inline constexpr double settling_bump_bottom = 0.25;
inline constexpr double settling_bump_peak = 0.75;
inline constexpr double settling_bump_top = 1.25;

namespace settling_detail {
inline constexpr double pi = 3.14159265358979323846;

inline void check_m(double m) {
  if (!(m > 0.0 && std::isfinite(m))) throw std::invalid_argument("settling_characteristics: m must be finite and > 0");
}
inline void check_amplitude(double A) {
  if (!(A >= 0.0 && A < 1.0)) throw std::invalid_argument("settling_characteristics: A must be in [0, 1)");
}
inline void check_fraction(double alpha) {
  if (!(alpha >= 0.0 && alpha < 1.0)) throw std::invalid_argument("settling_characteristics: alpha must be in [0, 1)");
}
inline void check_tau(double tau) {
  if (!(tau >= 0.0 && std::isfinite(tau)))
    throw std::domain_error("settling_characteristics: tau must be finite and >= 0");
}

/// λ and λ' without argument checks (α in [0, 1), m > 0).
inline double speed(settling_form f, double a, double m) {
  switch (f) {
    case settling_form::A:
      return -std::pow(1.0 - a, m);
    case settling_form::B:
      return -std::pow(1.0 - a, m - 1.0) * (1.0 - (m + 1.0) * a);
    case settling_form::C:
      return -std::pow(1.0 - a, m) * (1.0 - (m + 2.0) * a);
  }
  return 0.0;  // unreachable
}
inline double speed_derivative(settling_form f, double a, double m) {
  switch (f) {
    case settling_form::A:
      return m * std::pow(1.0 - a, m - 1.0);
    case settling_form::B:
      return m * std::pow(1.0 - a, m - 2.0) * (2.0 - (m + 1.0) * a);
    case settling_form::C:
      return (m + 1.0) * std::pow(1.0 - a, m - 1.0) * (2.0 - (m + 2.0) * a);
  }
  return 0.0;  // unreachable
}
inline double alpha0(double zeta, double A) {
  const double s = zeta - settling_bump_bottom;
  if (s < 0.0 || s > 1.0) return 0.0;
  return 0.5 * A * (1.0 - std::cos(2.0 * pi * s));
}
inline double alpha0_slope(double zeta, double A) {
  const double s = zeta - settling_bump_bottom;
  if (s < 0.0 || s > 1.0) return 0.0;
  return pi * A * std::sin(2.0 * pi * s);
}
/// Compression rate −dλ(α0(ξ))/dξ of the characteristic family at ξ.
inline double compression(settling_form f, double xi, double A, double m) {
  return -speed_derivative(f, alpha0(xi, A), m) * alpha0_slope(xi, A);
}

inline double breaking_time_uncached(settling_form f, double A, double m) {
  // Dense sampling of the compression rate on the bump, then golden-section refinement of the
  // best sample's neighbourhood (the rate is smooth, so the sampled maximum brackets the true one).
  constexpr int n = 20000;
  const auto xi_at = [](int i) { return settling_bump_bottom + static_cast<double>(i) / n; };
  int best_i = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const double r = compression(f, xi_at(i), A, m);
    if (r > best) {
      best = r;
      best_i = i;
    }
  }
  if (best_i > 0 && best_i < n) {
    double lo = xi_at(best_i - 1), hi = xi_at(best_i + 1);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = compression(f, x1, A, m), f2 = compression(f, x2, A, m);
    for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
      if (f1 < f2) {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = compression(f, x2, A, m);
      } else {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = compression(f, x1, A, m);
      }
    }
    best = std::fmax(best, std::fmax(f1, f2));
  }
  return best > 0.0 ? 1.0 / best : std::numeric_limits<double>::infinity();
}
}  // namespace settling_detail

/// Characteristic speed λ(α) = dF/dα of `form` (nondimensional, units of ω_s; negative = downwards).
/// Requires 0 ≤ alpha < 1 and m > 0 (std::invalid_argument otherwise).
inline double settling_speed(settling_form form, double alpha, double m = settling_default_m) {
  settling_detail::check_fraction(alpha);
  settling_detail::check_m(m);
  return settling_detail::speed(form, alpha, m);
}

/// dλ/dα of `form` (analytic):  A: m(1−α)^(m−1);  B: m(1−α)^(m−2)(2 − (m+1)α);
/// C: (m+1)(1−α)^(m−1)(2 − (m+2)α). Requires 0 ≤ alpha < 1 and m > 0 (std::invalid_argument).
inline double settling_speed_derivative(settling_form form, double alpha, double m = settling_default_m) {
  settling_detail::check_fraction(alpha);
  settling_detail::check_m(m);
  return settling_detail::speed_derivative(form, alpha, m);
}

/// Initial sediment fraction α0(ζ) = (A/2)[1 − cos(2π(ζ − 1/4))] on 1/4 ≤ ζ ≤ 5/4, 0 elsewhere.
/// Requires 0 ≤ A < 1 (std::invalid_argument); any finite ζ.
inline double initial_fraction(double zeta, double A) {
  settling_detail::check_amplitude(A);
  return settling_detail::alpha0(zeta, A);
}

/// Breaking time τ_b = 1 / max_ξ [−λ'(α0(ξ)) α0'(ξ)], the first crossing of characteristics
/// (the profile stays smooth for τ < τ_b). Returns +∞ where no characteristics converge
/// (e.g. A = 0). Maximum found by sampling the bump at 20001 points and golden-section
/// refinement: relative accuracy ~1e-15. Requires 0 ≤ A < 1, m > 0 (std::invalid_argument).
inline double breaking_time(settling_form form, double A, double m = settling_default_m) {
  settling_detail::check_amplitude(A);
  settling_detail::check_m(m);
  return settling_detail::breaking_time_uncached(form, A, m);
}

/// The smooth solution α(ζ, τ): α0(ξ) with ξ the foot of the characteristic through (ζ, τ),
/// ζ = ξ + λ(α0(ξ)) τ. Before breaking, ξ ↦ ξ + λ(α0(ξ)) τ is strictly increasing, and maps the
/// bump [1/4, 5/4] onto [1/4 − τ, 5/4 − τ] (α = 0 travels at λ(0) = −1), outside of which α = 0;
/// ξ is found by bisection to a bracket of 1e-13 and polished by safeguarded Newton steps, so α
/// is exact to round-off (~1e-15 absolute).
/// Requires 0 ≤ A < 1, m > 0 (std::invalid_argument), and 0 ≤ τ < min(τ_b, 1/4): the profile is
/// smooth and no sediment has reached the bed ζ = 0 (std::domain_error otherwise). τ_b is
/// memoised per thread for the last (form, A, m), so sampling a profile costs one τ_b evaluation.
inline double settling_fraction(settling_form form, double zeta, double tau, double A, double m = settling_default_m) {
  using namespace settling_detail;
  check_amplitude(A);
  check_m(m);
  check_tau(tau);
  if (tau >= 0.25) throw std::domain_error("settling_fraction: tau >= 1/4, the bump has reached the bed");
  struct memo {
    settling_form f;
    double A, m, tau_b;
    bool valid;
  };
  thread_local memo last{settling_form::A, 0.0, 0.0, 0.0, false};
  if (!(last.valid && last.f == form && last.A == A && last.m == m))
    last = memo{form, A, m, breaking_time_uncached(form, A, m), true};
  if (tau >= last.tau_b) throw std::domain_error("settling_fraction: tau >= breaking time, the profile has a shock");

  if (!(zeta > settling_bump_bottom - tau && zeta < settling_bump_top - tau)) return 0.0;
  const auto residual = [&](double xi) { return xi + speed(form, alpha0(xi, A), m) * tau - zeta; };
  double lo = settling_bump_bottom, hi = settling_bump_top;  // residual(lo) < 0 < residual(hi)
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) < 0.0 ? lo : hi) = mid;
  }
  double xi = 0.5 * (lo + hi);
  for (int it = 0; it < 3; ++it) {
    const double slope = 1.0 + tau * speed_derivative(form, alpha0(xi, A), m) * alpha0_slope(xi, A);
    const double next = xi - residual(xi) / slope;
    if (!(next >= lo && next <= hi)) break;  // keep the bracket
    xi = next;
  }
  return alpha0(xi, A);
}

/// Position ζ = 3/4 + λ(A) τ of the characteristic carrying the peak value A (from ξ = 3/4):
/// where the maximum of the profile sits while the solution is smooth, and after breaking until a
/// shock reaches this characteristic (open domain, no bed). Requires 0 ≤ A < 1, m > 0
/// (std::invalid_argument) and finite τ ≥ 0 (std::domain_error).
inline double peak_position(settling_form form, double tau, double A, double m = settling_default_m) {
  settling_detail::check_amplitude(A);
  settling_detail::check_m(m);
  settling_detail::check_tau(tau);
  return settling_bump_peak + settling_detail::speed(form, A, m) * tau;
}

}  // namespace twophase_sph::reference
