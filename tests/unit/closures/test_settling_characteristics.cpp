// Tests of twophase_sph/reference/settling_characteristics.hpp, the exact (characteristics) solution of the 1-D
// hindered-settling test for forms A, B, C, against the independent Python reference
// tests/data/settling_1d_reference.py (written separately, pure Python):
//   [out]  numbers printed in tests/data/settling_1d_reference_output.txt, i.e. the output
//          of `python3 settling_1d_reference.py`;
//   [run]  numbers from running the reference's own functions (exact_profile + interp, unchanged)
//          from the repository root:
//            python3 -c 'import sys; sys.path.insert(0, "tests/data")
//            import settling_1d_reference as r
//            for A, f in ((0.1, "B"), (0.1, "C"), (0.3, "A"), (0.3, "B"), (0.3, "C")):
//              p, s = r.exact_profile(A, 0.2, f)
//              print(A, f, s, ", ".join("%.6f" % r.interp(p, 0.05 + 0.05 * k) for k in range(22)))'
// and on properties that need no reference: λ is the derivative of each form's flux, the profile
// solves α_τ + λ(α) α_ζ = 0, and the sediment mass ∫α dζ stays A/2 while nothing reaches the bed.
#include "catch_compat.hpp"

#include <twophase_sph/reference/settling_characteristics.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace test_settling_characteristics {  // a test group compiles its sources as one unit

namespace st = twophase_sph::reference;
using st::settling_form;

namespace {
constexpr settling_form kForms[3] = {settling_form::A, settling_form::B, settling_form::C};

// Tolerances (absolute, nondimensional):
// [out] prints τ_b and peak positions to 4 decimals: half a unit of the last digit (5e-5) plus
// 1e-5 for the reference's own error (its τ_b samples 20000 points and differentiates λ
// numerically, ~1e-7; its peak is the characteristic from ξ = 3/4, a sample point).
constexpr double kFourDecimalTol = 6e-5;
// Profiles are printed to 6 decimals: 5e-7 rounding plus 1e-7 for the reference's linear
// interpolation between its 4001 characteristics (spacing h ≈ 2.75e-4 in ζ, error
// ≤ h²/8 max|α_ζζ| ≈ 6e-8 at A = 0.3).
constexpr double kSixDecimalTol = 6e-7;
// Mass: Gauss–Legendre quadrature on the exact support and the root solve are exact to ~1e-14,
// so 1e-8 relative leaves a wide margin while catching any error in the characteristic inversion
// (a wrong foot ξ or a support off by one grid step shows as 1e-4 or worse).
constexpr double kMassRelTol = 1e-8;
// Finite differences with step h = 1e-5 of functions that are exact to round-off: truncation
// ~h² × (third derivative ≤ 1e2) ≈ 1e-8, round-off ~1e-16/h ≈ 1e-11.
constexpr double kFiniteDifferenceTol = 1e-7;

int form_index(settling_form f) { return f == settling_form::A ? 0 : (f == settling_form::B ? 1 : 2); }

// The flux of each form, with F' = λ: A's conservative completion −[1 − (1−α)^(m+1)]/(m+1),
// B: −α(1−α)^m, C: −α(1−α)^(m+1) (as in the reference's make_law).
double flux(settling_form f, double a, double m) {
  switch (f) {
    case settling_form::A:
      return -(1.0 - std::pow(1.0 - a, m + 1.0)) / (m + 1.0);
    case settling_form::B:
      return -a * std::pow(1.0 - a, m);
    case settling_form::C:
      return -a * std::pow(1.0 - a, m + 1.0);
  }
  return 0.0;
}

// ∫ f over [a, b] by 5-point Gauss–Legendre on `panels` equal panels.
template <class F>
double gauss_legendre(F&& f, double a, double b, int panels) {
  static constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                  0.9061798459386640};
  static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                                  0.2369268850561891};
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h;
    for (int q = 0; q < 5; ++q) sum += w[q] * f(c + 0.5 * h * x[q]);
  }
  return 0.5 * h * sum;
}
}  // namespace

TEST_CASE("settling speeds are the derivatives of each form's flux", "[closures][settling]") {
  for (const double m : {1.65, 1.0, 2.4}) {
    for (const settling_form f : kForms) {
      CHECK_THAT(st::settling_speed(f, 0.0, m), tps_test::WithinAbs(-1.0, 1e-15));  // α = 0 falls at ω_s
      for (double a = 0.01; a < 0.6; a += 0.05) {
        const double h = 1e-5;
        const double dflux = (flux(f, a + h, m) - flux(f, a - h, m)) / (2 * h);
        CHECK_THAT(st::settling_speed(f, a, m), tps_test::WithinAbs(dflux, kFiniteDifferenceTol));
        const double dspeed = (st::settling_speed(f, a + h, m) - st::settling_speed(f, a - h, m)) / (2 * h);
        CHECK_THAT(st::settling_speed_derivative(f, a, m), tps_test::WithinAbs(dspeed, kFiniteDifferenceTol));
      }
    }
  }
  CHECK_THROWS_AS(st::settling_speed(settling_form::A, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(st::settling_speed(settling_form::B, -0.1), std::invalid_argument);
  CHECK_THROWS_AS(st::settling_speed(settling_form::C, 0.1, 0.0), std::invalid_argument);
}

TEST_CASE("initial bump spans z = 0.1 to 0.5 m with peak A at 0.3 m", "[closures][settling]") {
  CHECK(st::initial_fraction(0.2, 0.3) == 0.0);
  CHECK(st::initial_fraction(1.3, 0.3) == 0.0);
  CHECK_THAT(st::initial_fraction(0.25, 0.3), tps_test::WithinAbs(0.0, 1e-16));
  CHECK_THAT(st::initial_fraction(1.25, 0.3), tps_test::WithinAbs(0.0, 1e-16));
  CHECK_THAT(st::initial_fraction(0.75, 0.3), tps_test::WithinAbs(0.3, 1e-16));
  CHECK_THAT(st::initial_fraction(0.5, 0.3), tps_test::WithinAbs(0.15, 1e-15));
  CHECK_THROWS_AS(st::initial_fraction(0.5, 1.0), std::invalid_argument);
}

TEST_CASE("breaking times match the Python reference", "[closures][settling][reference]") {
  // [out] "Breaking (first characteristic crossing) time tau_b" table, columns form A, B, C.
  const double amp[7] = {0.02, 0.05, 0.10, 0.20, 0.30, 0.40, 0.50};
  const double tau_b[7][3] = {{9.7088, 4.8702, 3.0778}, {3.9218, 1.9770, 1.2768}, {1.9934, 1.0132, 0.6773},
                              {1.0303, 0.5324, 0.3780}, {0.7101, 0.3730, 0.2777}, {0.5506, 0.2936, 0.2268},
                              {0.4552, 0.2461, 0.1955}};
  for (int i = 0; i < 7; ++i)
    for (const settling_form f : kForms) {
      INFO("A = " << amp[i] << ", form "
                  << "ABC"[form_index(f)]);
      CHECK_THAT(st::breaking_time(f, amp[i]), tps_test::WithinAbs(tau_b[i][form_index(f)], kFourDecimalTol));
    }
  CHECK(st::breaking_time(settling_form::C, 0.0) == std::numeric_limits<double>::infinity());
}

TEST_CASE("peak positions match the Python reference", "[closures][settling][reference]") {
  // [out] "=== A = ..., form ... ===" blocks: "peak=... at zeta=..." for τ = 0, 0.1, 0.2, 0.25, 1.
  // τ = 1 is past breaking (open domain, no bed) and kept only where the reference's peak value is
  // still A, i.e. the shock has not reached the peak's characteristic yet.
  struct row {
    double A;
    settling_form f;
    double zeta[5];  // τ = 0, 0.1, 0.2, 0.25, 1 (NaN: peak eroded by the shock at τ = 1)
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const row rows[] = {{0.1, settling_form::A, {0.7500, 0.6660, 0.5819, 0.5399, -0.0904}},
                      {0.1, settling_form::B, {0.7500, 0.6814, 0.6127, 0.5784, 0.0637}},
                      {0.1, settling_form::C, {0.7500, 0.6966, 0.6433, 0.6166, 0.2163}},
                      {0.3, settling_form::A, {0.7500, 0.6945, 0.6390, 0.6112, 0.1948}},
                      {0.3, settling_form::B, {0.7500, 0.7337, 0.7175, 0.7094, nan}},
                      {0.3, settling_form::C, {0.7500, 0.7553, 0.7605, 0.7632, nan}}};
  const double taus[5] = {0.0, 0.1, 0.2, 0.25, 1.0};
  for (const row& r : rows)
    for (int k = 0; k < 5; ++k) {
      if (std::isnan(r.zeta[k])) continue;
      INFO("A = " << r.A << ", form "
                  << "ABC"[form_index(r.f)] << ", tau = " << taus[k]);
      CHECK_THAT(st::peak_position(r.f, taus[k], r.A), tps_test::WithinAbs(r.zeta[k], kFourDecimalTol));
      // The smooth profile takes its maximum A there (τ < 1/4 and before breaking).
      if (taus[k] < 0.25)
        CHECK_THAT(st::settling_fraction(r.f, st::peak_position(r.f, taus[k], r.A), taus[k], r.A),
                   tps_test::WithinAbs(r.A, 1e-14));
    }
  CHECK_THROWS_AS(st::peak_position(settling_form::A, -0.1, 0.1), std::domain_error);
}

TEST_CASE("smooth profiles match the Python reference", "[closures][settling][reference]") {
  // α at ζ = 0.05 + 0.05 k, k = 0..21, τ = 0.2 (all before breaking: τ_b ≥ 0.2777).
  struct profile {
    double A;
    settling_form f;
    double alpha[22];
  };
  const profile profiles[] = {
      // [out] "Sample profile A=0.1, form A, tau=0.2 (zeta, alpha)".
      {0.1, settling_form::A, {0.000000, 0.002372, 0.009009, 0.019046, 0.031509, 0.045372, 0.059591, 0.073105,
                               0.084858, 0.093815, 0.099017, 0.099674, 0.095303, 0.085918, 0.072213, 0.055652,
                               0.038324, 0.022516, 0.010176, 0.002529, 0.000000, 0.000000}},
      // [run] the same table for forms B and C, and for A = 0.3.
      {0.1, settling_form::B, {0.000000, 0.002302, 0.008538, 0.017741, 0.029028, 0.041592, 0.054670, 0.067506,
                               0.079314, 0.089255, 0.096419, 0.099842, 0.098573, 0.091854, 0.079492, 0.062412,
                               0.043053, 0.024879, 0.010913, 0.002617, 0.000000, 0.000000}},
      {0.1, settling_form::C, {0.000000, 0.002224, 0.008047, 0.016447, 0.026652, 0.038039, 0.050056, 0.062157,
                               0.073757, 0.084188, 0.092670, 0.098280, 0.099955, 0.096541, 0.086989, 0.070924,
                               0.049897, 0.028459, 0.011983, 0.002736, 0.000000, 0.000000}},
      {0.3, settling_form::A, {0.000000, 0.006712, 0.024380, 0.049948, 0.081037, 0.115695, 0.152178, 0.188777,
                               0.223668, 0.254797, 0.279766, 0.295775, 0.299634, 0.287961, 0.257869, 0.208797,
                               0.146128, 0.083387, 0.035348, 0.008142, 0.000000, 0.000000}},
      {0.3, settling_form::B, {0.000000, 0.006200, 0.021387, 0.042362, 0.067298, 0.094999, 0.124565, 0.155200,
                               0.186091, 0.216294, 0.244614, 0.269459, 0.288647, 0.299136, 0.296578, 0.274443,
                               0.222534, 0.133081, 0.047931, 0.009206, 0.000000, 0.000000}},
      {0.3, settling_form::C, {0.000000, 0.005697, 0.018798, 0.036356, 0.057090, 0.080327, 0.105635, 0.132664,
                               0.161028, 0.190197, 0.219354, 0.247219, 0.271857, 0.290529, 0.299678, 0.294955,
                               0.270517, 0.214672, 0.091697, 0.011096, 0.000000, 0.000000}}};
  for (const profile& p : profiles)
    for (int k = 0; k < 22; ++k) {
      const double zeta = 0.05 + 0.05 * k;
      INFO("A = " << p.A << ", form "
                  << "ABC"[form_index(p.f)] << ", zeta = " << zeta);
      CHECK_THAT(st::settling_fraction(p.f, zeta, 0.2, p.A), tps_test::WithinAbs(p.alpha[k], kSixDecimalTol));
    }
}

TEST_CASE("profile is carried along characteristics and stays on its support", "[closures][settling]") {
  // α_τ + λ(α) α_ζ = 0 by central differences, on a grid inside the bump, for A = 0.2, τ = 0.15.
  const double A = 0.2, tau = 0.15, h = 1e-5;
  for (const settling_form f : kForms) {
    INFO("form "
         << "ABC"[form_index(f)]);
    for (double zeta = 0.12; zeta < 1.08; zeta += 0.03) {
      const double a = st::settling_fraction(f, zeta, tau, A);
      const double a_tau = (st::settling_fraction(f, zeta, tau + h, A) - st::settling_fraction(f, zeta, tau - h, A)) /
                           (2 * h);
      const double a_zeta = (st::settling_fraction(f, zeta + h, tau, A) - st::settling_fraction(f, zeta - h, tau, A)) /
                            (2 * h);
      CHECK_THAT(a_tau + st::settling_speed(f, a) * a_zeta, tps_test::WithinAbs(0.0, kFiniteDifferenceTol));
    }
    // Support [1/4 − τ, 5/4 − τ]: α = 0 outside, > 0 inside ([out] prints [0.1503, 1.1497] at
    // τ = 0.1, the first and last of its samples above 1e-6 A, ~3e-4 inside the true edges).
    CHECK(st::settling_fraction(f, 0.25 - tau - 1e-9, tau, A) == 0.0);
    CHECK(st::settling_fraction(f, 1.25 - tau + 1e-9, tau, A) == 0.0);
    CHECK(st::settling_fraction(f, 0.25 - tau + 1e-3, tau, A) > 0.0);
    CHECK(st::settling_fraction(f, 1.25 - tau - 1e-3, tau, A) > 0.0);
    CHECK(st::settling_fraction(f, -0.5, tau, A) == 0.0);
    CHECK(st::settling_fraction(f, 2.0, tau, A) == 0.0);
  }
}

TEST_CASE("sediment mass is conserved before the bump reaches the bed", "[closures][settling]") {
  // ∫α dζ = ∫α0 dζ = A/2 for τ < 1/4 (the change of variables ζ = ξ + λ(α0(ξ))τ preserves it for
  // any λ, so this checks the characteristic inversion and the support, independently of the
  // reference). The integrand is smooth on the support, so the quadrature is split at its edges;
  // the outer pieces check that α = 0 there.
  const double A = 0.2;
  for (const settling_form f : kForms)
    for (const double tau : {0.1, 0.2}) {
      INFO("form "
           << "ABC"[form_index(f)] << ", tau = " << tau);
      const auto alpha = [&](double zeta) { return st::settling_fraction(f, zeta, tau, A); };
      const double lo = 0.25 - tau, hi = 1.25 - tau;
      const double inside = gauss_legendre(alpha, lo, hi, 400);
      const double outside = gauss_legendre(alpha, lo - 0.2, lo, 20) + gauss_legendre(alpha, hi, hi + 0.2, 20);
      CHECK_THAT(inside, tps_test::WithinRel(0.5 * A, kMassRelTol));
      CHECK(outside == 0.0);
    }
}

TEST_CASE("settling_fraction refuses times past breaking or bed contact", "[closures][settling]") {
  // A = 0.5, form C breaks at τ_b = 0.1955 ([out]), before the bump reaches the bed (τ = 1/4).
  const double tb = st::breaking_time(settling_form::C, 0.5);
  CHECK_NOTHROW(st::settling_fraction(settling_form::C, 0.9, 0.999 * tb, 0.5));
  CHECK_THROWS_AS(st::settling_fraction(settling_form::C, 0.9, tb, 0.5), std::domain_error);
  CHECK_THROWS_AS(st::settling_fraction(settling_form::C, 0.9, 0.2, 0.5), std::domain_error);
  // Just before breaking the map ξ ↦ ζ is still invertible: the profile stays within [0, A].
  for (double zeta = 0.06; zeta < 1.05; zeta += 0.01) {
    const double a = st::settling_fraction(settling_form::C, zeta, 0.999 * tb, 0.5);
    CHECK(a >= 0.0);
    CHECK(a <= 0.5);
  }
  CHECK_THROWS_AS(st::settling_fraction(settling_form::A, 0.5, 0.25, 0.1), std::domain_error);
  CHECK_THROWS_AS(st::settling_fraction(settling_form::A, 0.5, -0.01, 0.1), std::domain_error);
  CHECK_THROWS_AS(st::settling_fraction(settling_form::A, 0.5, 0.1, 1.2), std::invalid_argument);
}

}  // namespace test_settling_characteristics
