// Tests of kernels/wendland_c4.hpp against a reference polynomial written out independently here
// (expanded monomial form, not the factorised form of the header). Checks: kernel_checks.hpp.
#include "kernel_checks.hpp"

#include <twophase_sph/kernels/wendland_c4.hpp>

namespace test_wendland_c4 {  // a test group compiles its sources as one unit

namespace {
constexpr double pi = tps_test::kPi;
// W(q) h^Dim / σ' as monomials in q = r/h (coefficients from exact rational expansion)
double shape(double q) {
  const double c[] = {1, 0, -7.0 / 3, 0, 35.0 / 8, -14.0 / 3, 35.0 / 16, -1.0 / 2, 35.0 / 768};
  double s = 0;
  for (int i = 8; i >= 0; --i) s = s * q + c[i];
  return s;
}
}  // namespace

TEST_CASE("wendland_c4 2D: normalisation, shape, support, symmetry, lattice sums", "[kernels][wendland_c4]") {
  tps_test::check_kernel<twophase_sph::kernels::wendland_c4, 2>(shape, 9.0 / (4 * pi), {});
}
TEST_CASE("wendland_c4 3D: normalisation, shape, support, symmetry, lattice sums", "[kernels][wendland_c4]") {
  tps_test::check_kernel<twophase_sph::kernels::wendland_c4, 3>(shape, 495.0 / (256 * pi), {});
}
TEST_CASE("wendland_c4 on the device system equals the host", "[kernels][wendland_c4][device]") {
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c4, 2, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c4, 3, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c4, 2, double>();
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c4, 3, double>();
}

}  // namespace test_wendland_c4
