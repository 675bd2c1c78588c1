// Tests of operators/sps_stress.hpp and closures/turbulence.hpp on the device system: for a
// uniform shear u = (γ z, 0) on a lattice, the pass returns the Smagorinsky stress of the
// lattice-sum velocity gradient. Tolerances:
// - the gradient: G_xz from the pass equals the lattice sum γ Σ_b V_b (z_b − z_a) ∂_z W_ab written
//   independently here, within kRoundoff = 1e-12 relative (same sum, other order);
// - the stress: τ_xz/ρ = ν_t (G_xz + G_zx), ν_t = (C_s Δ)² |S| with |S| = |G_xz| exactly for a pure
//   shear; diagonal terms −⅔ C_I Δ² |S|² (trace-free part vanishes): 1e-12 relative.
// - walls hold zero stress.
#include "catch_compat.hpp"

#include <twophase_sph/closures/turbulence.hpp>
#include <twophase_sph/core/particle_set.hpp>
#include <twophase_sph/kernels/wendland_c2.hpp>
#include <twophase_sph/neighbours/cell_list.hpp>
#include <twophase_sph/operators/sps_stress.hpp>

#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>

#include <cmath>

namespace test_sps_stress {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

TEST_CASE("SPS stress of a uniform shear", "[operators][sps]") {
  using fields = tps::field_list<f::position, f::velocity, f::density, f::mass, f::kind, f::id, f::sps_stress>;
  const int n = 24;
  const double dx = 0.01, gamma = 3.0, rho0 = 1000, kRoundoff = 1e-12;
  tps::particle_set<2, double, fields, tps::memory::host> host(n * n);
  for (int i = 0; i < n * n; ++i) {
    const double x = (i % n + 0.5) * dx, z = (i / n + 0.5) * dx;
    host.component<f::position>(0)[i] = x;
    host.component<f::position>(1)[i] = z;
    host.component<f::velocity>(0)[i] = gamma * z;
    host.component<f::density>()[i] = rho0;
    host.component<f::mass>()[i] = rho0 * dx * dx;
    host.component<f::kind>()[i] = (i / n == 0) ? 1 : 0;  // bottom row: wall
    host.component<f::id>()[i] = std::uint32_t(i);
  }
  tps::particle_set<2, double, fields> dev(host);
  tps::neighbours::domain<2, double> box;
  box.hi = tps::vec<2, double>(n * dx, n * dx);
  const tps::kernels::wendland_c2<2, double> kernel(1.3 * dx);
  tps::neighbours::cell_list<2, double> cells;
  cells.build(dev, box, kernel.support_radius());
  tps::closures::smagorinsky_sps<2, double> sps({}, tps::closure_context<double>{dx});
  auto v = dev.view();
  thrust::for_each(thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n * n),
                   tps::operators::sps_stress_pass<2, double, decltype(v), decltype(kernel), decltype(sps)>{
                       v, cells.view(dev), kernel, sps});
  tps::check_device("sps_stress_pass");
  host.assign(dev);

  // lattice sum of the gradient for an interior particle, independently
  double g_xz = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      if (!i && !j) continue;
      const double rx = -i * dx, rz = -j * dx, r = std::hypot(rx, rz);  // r_ab = x_a − x_b
      g_xz += dx * dx * (gamma * j * dx) * rz * kernel.grad_factor(r);
    }
  const double cs = sps.prm.c_s, ci = sps.prm.c_i;
  const double nu_t = cs * cs * dx * dx * std::abs(g_xz);
  int checked = 0;
  for (int i = 0; i < n * n; ++i) {
    const double x = host.component<f::position>(0)[i], z = host.component<f::position>(1)[i];
    if (host.component<f::kind>()[i] == 1) {
      for (int k = 0; k < 3; ++k) CHECK(host.component<f::sps_stress>(k)[i] == 0.0);
      continue;
    }
    if (x < 4 * dx || x > (n - 4) * dx || z < 4 * dx || z > (n - 4) * dx) continue;  // full support only
    ++checked;
    CHECK_THAT(host.component<f::sps_stress>(2)[i], tps_test::WithinRel(nu_t * g_xz, kRoundoff));
    const double iso = -2.0 / 3.0 * ci * dx * dx * g_xz * g_xz;
    CHECK_THAT(host.component<f::sps_stress>(0)[i], tps_test::WithinRel(iso, kRoundoff));
    CHECK_THAT(host.component<f::sps_stress>(1)[i], tps_test::WithinRel(iso, kRoundoff));
  }
  CHECK(checked > 100);
  CHECK_THAT(g_xz, tps_test::WithinRel(gamma, 0.05));  // the lattice first moment is within a few % of I
}

}  // namespace test_sps_stress
