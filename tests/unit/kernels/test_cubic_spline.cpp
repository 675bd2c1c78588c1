// Tests of kernels/cubic_spline.hpp against a reference polynomial written out independently here
// (expanded monomial form, not the factorised form of the header). Checks: kernel_checks.hpp.
#include "kernel_checks.hpp"

#include <twophase_sph/kernels/cubic_spline.hpp>

namespace test_cubic_spline {  // a test group compiles its sources as one unit

namespace {
constexpr double pi = tps_test::kPi;
// W(q) h^Dim / σ' as monomials in q = r/h (coefficients from exact rational expansion)
double shape(double q) {
  if (q < 1) return 1 - 1.5 * q * q + 0.75 * q * q * q;
  return 2 - 3 * q + 1.5 * q * q - 0.25 * q * q * q;  // (2 - q)^3 / 4 expanded
}
}  // namespace

TEST_CASE("cubic_spline 2D: normalisation, shape, support, symmetry, lattice sums", "[kernels][cubic_spline]") {
  tps_test::check_kernel<twophase_sph::kernels::cubic_spline, 2>(shape, 10.0 / (7 * pi), {1.0});
}
TEST_CASE("cubic_spline 3D: normalisation, shape, support, symmetry, lattice sums", "[kernels][cubic_spline]") {
  tps_test::check_kernel<twophase_sph::kernels::cubic_spline, 3>(shape, 1.0 / pi, {1.0});
}
TEST_CASE("cubic_spline on the device system equals the host", "[kernels][cubic_spline][device]") {
  tps_test::check_kernel_device<twophase_sph::kernels::cubic_spline, 2, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::cubic_spline, 3, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::cubic_spline, 2, double>();
  tps_test::check_kernel_device<twophase_sph::kernels::cubic_spline, 3, double>();
}

}  // namespace test_cubic_spline
