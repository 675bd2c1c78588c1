// Guards: a blow-up stops the run with a diagnostic naming the step, the time, the particle id
// and the field, and what was written before stays readable.
#include "catch_compat.hpp"

#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>
#include <twophase_sph/simulation.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace test_guards {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
using sim_t = tps::simulation<2, double, tps::single_phase<>>;
sim_t make() {
  tps::scenes::tank_geometry<double> geo;
  geo.dx = 0.146 / 10;
  sim_t::parameters p;
  p.eos.c0 = 25;
  return sim_t(tps::scenes::water_column_in_tank<2, double>(geo), p);
}
/// Index (in the current order) of the fluid particle with the given id.
int index_of(const sim_t& sim, std::uint32_t id) {
  const auto h = sim.host_copy();
  for (int i = 0; i < h.size(); ++i)
    if (h.component<f::id>()[i] == id) return i;
  return -1;
}
std::string message_of_next_step(sim_t& sim) {
  try {
    sim.step();
  } catch (const tps::blow_up_error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("a NaN velocity stops the run naming step, time, particle and field", "[validation][guards]") {
  auto sim = make();
  for (int i = 0; i < 3; ++i) sim.step();
  const int i = index_of(sim, 7);  // id 7 is a water particle (water is filled first)
  REQUIRE(i >= 0);
  sim.particles().component<f::velocity>(1)[i] = std::numeric_limits<double>::quiet_NaN();
  const std::string m = message_of_next_step(sim);
  INFO(m);
  CHECK(m.find("step 4") != std::string::npos);
  CHECK(m.find("time") != std::string::npos);
  CHECK(m.find("id 7") != std::string::npos);
  // the NaN velocity reaches the position in the predictor, caught by the neighbour search
  CHECK((m.find("velocity") != std::string::npos || m.find("not finite") != std::string::npos));
}

TEST_CASE("a particle thrown out of the domain stops the run", "[validation][guards]") {
  auto sim = make();
  sim.step();
  const int i = index_of(sim, 3);
  REQUIRE(i >= 0);
  sim.particles().component<f::position>(0)[i] = 50.0;  // far outside the tank and the domain
  const std::string m = message_of_next_step(sim);
  INFO(m);
  CHECK(m.find("id 3") != std::string::npos);
  CHECK(m.find("outside the domain") != std::string::npos);
  CHECK(m.find("step 2") != std::string::npos);
}

TEST_CASE("a runaway speed stops the run", "[validation][guards]") {
  auto sim = make();
  sim.step();
  const int i = index_of(sim, 5);
  REQUIRE(i >= 0);
  sim.particles().component<f::velocity>(0)[i] = 1e4;  // far above the sound speed 25 m/s
  const std::string m = message_of_next_step(sim);
  INFO(m);
  CHECK(m.find("id 5") != std::string::npos);
  CHECK(m.find("step 2") != std::string::npos);
}

TEST_CASE("bad parameters and scenes are refused with the allowed range", "[validation][guards]") {
  tps::scenes::tank_geometry<double> geo;
  geo.dx = 0.146 / 10;
  const auto scene = tps::scenes::water_column_in_tank<2, double>(geo);
  auto message = [&](auto&& edit) {
    sim_t::parameters p;
    p.eos.c0 = 25;
    edit(p);
    try {
      sim_t s(scene, p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(message([](auto& p) { p.cfl = 2; }).find("cfl must be in (0, 1]") != std::string::npos);
  CHECK(message([](auto& p) { p.h_over_dx = 0.5; }).find("h_over_dx must be in [1, 3]") != std::string::npos);
  CHECK(message([](auto& p) { p.eos.c0 = -1; }).find("c0") != std::string::npos);
  tps::scenes::tank_geometry<double> too_big = geo;
  too_big.water_height = 2;
  CHECK_THROWS_AS((tps::scenes::water_column_in_tank<2, double>(too_big)), std::invalid_argument);
}

TEST_CASE("a user-fixed time step is used as given", "[validation][time_step]") {
  tps::scenes::tank_geometry<double> geo;
  geo.dx = 0.146 / 10;
  sim_t::parameters p;
  p.eos.c0 = 25;
  p.fixed_dt = 2.5e-5;
  sim_t sim(tps::scenes::water_column_in_tank<2, double>(geo), p);
  for (int i = 0; i < 4; ++i) sim.step();
  CHECK(sim.last_dt() == 2.5e-5);
  CHECK_THAT(sim.time(), tps_test::WithinRel(1e-4, 1e-12));
  sim_t::parameters q = p;
  q.fixed_dt = 0;  // adaptive: CFL 0.2 of h / (c0 + |u|) at rest
  sim_t adaptive(tps::scenes::water_column_in_tank<2, double>(geo), q);
  adaptive.step();
  const double h = 1.3 * geo.dx;
  CHECK(adaptive.last_dt() <= 0.2 * h / 25 * (1 + 1e-12));
  CHECK(adaptive.last_dt() > 0.1 * h / 25);
}

}  // namespace test_guards
