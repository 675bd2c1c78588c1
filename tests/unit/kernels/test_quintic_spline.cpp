// Tests of kernels/quintic_spline.hpp against a reference polynomial written out independently here
// (expanded monomial form, not the factorised form of the header). Checks: kernel_checks.hpp.
#include "kernel_checks.hpp"

#include <twophase_sph/kernels/quintic_spline.hpp>

namespace test_quintic_spline {  // a test group compiles its sources as one unit

namespace {
constexpr double pi = tps_test::kPi;
// W(q) h^Dim / σ' as monomials in q = r/h (coefficients from exact rational expansion)
double shape(double q) {
  // piecewise expansions of (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5 on [0,1), [1,2), [2,3)
  const double c0[] = {66, 0, -60, 0, 30, -10}, c1[] = {51, 75, -210, 150, -45, 5},
               c2[] = {243, -405, 270, -90, 15, -1};
  const double* c = q < 1 ? c0 : (q < 2 ? c1 : c2);
  double s = 0;
  for (int i = 5; i >= 0; --i) s = s * q + c[i];
  return s;
}
}  // namespace

TEST_CASE("quintic_spline 2D: normalisation, shape, support, symmetry, lattice sums", "[kernels][quintic_spline]") {
  tps_test::check_kernel<twophase_sph::kernels::quintic_spline, 2>(shape, 7.0 / (478 * pi), {1.0, 2.0});
}
TEST_CASE("quintic_spline 3D: normalisation, shape, support, symmetry, lattice sums", "[kernels][quintic_spline]") {
  tps_test::check_kernel<twophase_sph::kernels::quintic_spline, 3>(shape, 1.0 / (120 * pi), {1.0, 2.0});
}
TEST_CASE("quintic_spline on the device system equals the host", "[kernels][quintic_spline][device]") {
  tps_test::check_kernel_device<twophase_sph::kernels::quintic_spline, 2, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::quintic_spline, 3, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::quintic_spline, 2, double>();
  tps_test::check_kernel_device<twophase_sph::kernels::quintic_spline, 3, double>();
}

}  // namespace test_quintic_spline
