// Backend equality of the two-phase model: the device system (OMP or CUDA) and the host system
// (serial C++) give the same particles after 100 steps of the sand-dump scene (dx = 1 cm,
// double, every closure the stress pass uses switched on: contact pressure and the damped
// Smagorinsky model, plus the default mixture Shepard filter), matched by id.
// Tolerances: positions within kBackendTol = 1e-9 dx, sediment fractions within 1e-9 absolute,
// velocities within kBackendTol/Δt: the passes gather in the same neighbour order on every
// backend, so only the compiler's floating-point contraction (FMA on the GPU) and libm
// (pow, log, exp on the device) differ, at round-off (1e-16) amplified over 100 steps of a flow
// that is not chaotic on that time.
#include "catch_compat.hpp"
#include "particles_by_id.hpp"

#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <cmath>
#include <vector>

namespace test_two_phase_backends {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;
namespace c = twophase_sph::closures;

namespace {
using physics = tps::two_phase<tps::sediment_pressure<c::contact_pressure>, tps::turbulence<c::damped_smagorinsky>>;
template <class Space>
using sim_t = tps::simulation<2, double, physics, Space>;

using tps_test::field_by_id;
using tps_test::largest_difference;
}  // namespace

TEST_CASE("two-phase: device system and host system give the same particles", "[validation][backend][two_phase]") {
  tps::scenes::sand_dump_geometry g;
  g.dx = 0.01;
  g.tank_length = 0.3, g.water_depth = 0.2, g.tank_height = 0.25;
  g.block_width = g.block_height = 0.06, g.block_top = 0.18, g.alpha0 = 0.55;  // dense: contact pressure acts
  const auto scene = tps::scenes::sand_dump_2d<double>(g);
  sim_t<tps::memory::device>::parameters p;
  p.eos.c0 = 15;
  p.drag.omega_s = 0.03;
  p.viscosity.alpha = 0.05;
  sim_t<tps::memory::device> dev(scene, p);
  sim_t<tps::memory::host> host(scene, sim_t<tps::memory::host>::parameters(p));
  for (int i = 0; i < 100; ++i) dev.step(), host.step();
  CHECK_THAT(dev.time(), tps_test::WithinRel(host.time(), 1e-12));
  const double kBackendTol = 1e-9 * scene.dx;
  for (int d = 0; d < 2; ++d) {
    CHECK(largest_difference(field_by_id(dev.particles(), f::position{}, d),
                             field_by_id(host.particles(), f::position{}, d)) <= kBackendTol);
    CHECK(largest_difference(field_by_id(dev.particles(), f::velocity{}, d),
                             field_by_id(host.particles(), f::velocity{}, d)) <= kBackendTol / host.last_dt());
    CHECK(largest_difference(field_by_id(dev.particles(), f::sediment_velocity{}, d),
                             field_by_id(host.particles(), f::sediment_velocity{}, d)) <= kBackendTol / host.last_dt());
  }
  CHECK(largest_difference(field_by_id(dev.particles(), f::sediment_fraction{}, 0),
                           field_by_id(host.particles(), f::sediment_fraction{}, 0)) <= 1e-9);
  const auto od = dev.observe(), oh = host.observe();
  CHECK_THAT(od.sediment_volume, tps_test::WithinRel(oh.sediment_volume, 1e-13));
  CHECK(od.alpha_max < 0.58);  // the contact pressure keeps the block below maximum packing
}

}  // namespace test_two_phase_backends
