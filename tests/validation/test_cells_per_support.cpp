// Cells per support radius (simulation parameter cells_per_support, neighbours::cell_grid): with
// 2 cells per support the neighbour search tests fewer candidates, but every particle must see
// the same neighbours, so a run gives the particles of the run with 1, matched by id:
// - the 2D dam break, single phase (100 steps, double);
// - SPHERIC test 2 in 3D at a coarse dx, single phase (40 steps, double), where the row trimming
//   acts along y and z;
// - the 2D sand dump, two-phase with contact pressure and the damped Smagorinsky model (100 steps,
//   double): the stress pass and the sediment sums go through the same search.
// Tolerances: positions within kCellTol = 1e-9 dx, velocities within kCellTol/Δt, sediment
// fractions within 1e-9. The neighbours are the same, but the particles of a cell are summed in
// another order (a reach-2 cell is half of a reach-1 cell), which changes sums at round-off
// (1e-16 relative); 100 steps of these flows amplify round-off by far less than 10^6.
#include "catch_compat.hpp"
#include "particles_by_id.hpp"

#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>
#include <twophase_sph/simulation.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace test_cells_per_support {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;
namespace c = twophase_sph::closures;

namespace {
using tps_test::field_by_id;
using tps_test::largest_difference;

/// Runs `steps` steps with 1 and with 2 cells per support, compares positions and velocities,
/// then calls also(one, two) for the model's own fields.
struct nothing_more {
  template <class Sim>
  void operator()(const Sim&, const Sim&) const {}
};
template <int Dim, class Sim, class Scene, class Also = nothing_more>
void compare_runs(const Scene& scene, typename Sim::parameters p, int steps, Also also = {}) {
  p.cells_per_support = 1;
  Sim one(scene, p);
  p.cells_per_support = 2;
  Sim two(scene, p);
  for (int i = 0; i < steps; ++i) one.step(), two.step();
  REQUIRE(one.memory_bytes() < two.memory_bytes());  // the finer grid is in use: more cell ranges
  CHECK_THAT(two.time(), tps_test::WithinRel(one.time(), 1e-12));
  const double kCellTol = 1e-9 * scene.dx;
  double moved = 0;
  for (int d = 0; d < Dim; ++d) {
    const auto x1 = field_by_id(one.particles(), f::position{}, d), x2 = field_by_id(two.particles(), f::position{}, d);
    const auto u1 = field_by_id(one.particles(), f::velocity{}, d), u2 = field_by_id(two.particles(), f::velocity{}, d);
    INFO("axis " << d << ": position difference " << largest_difference(x1, x2) << " m, velocity "
                 << largest_difference(u1, u2) << " m/s");
    CHECK(largest_difference(x1, x2) <= kCellTol);
    CHECK(largest_difference(u1, u2) <= kCellTol / one.last_dt());
    for (double u : u1) moved = std::max(moved, std::abs(u));
  }
  CHECK(moved > 1e-3);  // the flow moved: the comparison has teeth
  also(one, two);
}
}  // namespace

TEST_CASE("two cells per support radius give the particles of one: 2D dam break", "[validation][cells_per_support]") {
  using sim_t = tps::simulation<2, double, tps::single_phase<>>;
  tps::scenes::tank_geometry<double> geo;
  geo.dx = 0.146 / 12;
  const auto scene = tps::scenes::water_column_in_tank<2, double>(geo);
  sim_t::parameters p;
  p.eos.c0 = 10 * std::sqrt(2 * 9.81 * 0.292);
  compare_runs<2, sim_t>(scene, p, 100);
}

TEST_CASE("two cells per support radius give the particles of one: SPHERIC test 2 in 3D",
          "[validation][cells_per_support]") {
  using sim_t = tps::simulation<3, double, tps::single_phase<>>;
  const auto scene = tps::scenes::spheric_test2<double>(0.06);
  sim_t::parameters p;
  p.eos.c0 = 10 * std::sqrt(9.81 * 0.55 * 2);
  compare_runs<3, sim_t>(scene, p, 40);
}

TEST_CASE("two cells per support radius give the particles of one: two-phase sand dump",
          "[validation][cells_per_support][two_phase]") {
  using physics = tps::two_phase<tps::sediment_pressure<c::contact_pressure>, tps::turbulence<c::damped_smagorinsky>>;
  using sim_t = tps::simulation<2, double, physics>;
  tps::scenes::sand_dump_geometry g;
  g.dx = 0.01;
  g.tank_length = 0.3, g.water_depth = 0.2, g.tank_height = 0.25;
  g.block_width = g.block_height = 0.06, g.block_top = 0.18, g.alpha0 = 0.55;
  const auto scene = tps::scenes::sand_dump_2d<double>(g);
  sim_t::parameters p;
  p.eos.c0 = 15;
  p.drag.omega_s = 0.03;
  p.viscosity.alpha = 0.05;
  compare_runs<2, sim_t>(scene, p, 100, [](const sim_t& one, const sim_t& two) {
    CHECK(largest_difference(field_by_id(one.particles(), f::sediment_fraction{}, 0),
                             field_by_id(two.particles(), f::sediment_fraction{}, 0)) <= 1e-9);
    for (int d = 0; d < 2; ++d)
      CHECK(largest_difference(field_by_id(one.particles(), f::sediment_velocity{}, d),
                               field_by_id(two.particles(), f::sediment_velocity{}, d)) <= 1e-9 * 0.01 / one.last_dt());
  });
}

}  // namespace test_cells_per_support
