// Tests of kernels/wendland_c2.hpp against a reference polynomial written out independently here
// (expanded monomial form, not the factorised form of the header). Checks: kernel_checks.hpp.
#include "kernel_checks.hpp"

#include <twophase_sph/kernels/wendland_c2.hpp>

namespace test_wendland_c2 {  // a test group compiles its sources as one unit

namespace {
constexpr double pi = tps_test::kPi;
// W(q) h^Dim / σ' as monomials in q = r/h (coefficients from exact rational expansion)
double shape(double q) {
  const double c[] = {1, 0, -5.0 / 2, 5.0 / 2, -15.0 / 16, 1.0 / 8};
  double s = 0;
  for (int i = 5; i >= 0; --i) s = s * q + c[i];
  return s;
}
}  // namespace

TEST_CASE("wendland_c2 2D: normalisation, shape, support, symmetry, lattice sums", "[kernels][wendland_c2]") {
  tps_test::check_kernel<twophase_sph::kernels::wendland_c2, 2>(shape, 7.0 / (4 * pi), {});
}
TEST_CASE("wendland_c2 3D: normalisation, shape, support, symmetry, lattice sums", "[kernels][wendland_c2]") {
  tps_test::check_kernel<twophase_sph::kernels::wendland_c2, 3>(shape, 21.0 / (16 * pi), {});
}
TEST_CASE("wendland_c2 on the device system equals the host", "[kernels][wendland_c2][device]") {
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c2, 2, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c2, 3, float>();
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c2, 2, double>();
  tps_test::check_kernel_device<twophase_sph::kernels::wendland_c2, 3, double>();
}

}  // namespace test_wendland_c2
