// The initial pressure of a two-phase scene: one quadrature (scenes::mixture_column_pressure)
// behind scenes::set_sediment and the simulation's own mixture pressure of a scene that fills
// sediment_fraction directly, and one source for the water and grain densities.
// Tolerances: a uniform α_s gives the same bits both ways (same samples of the same ρ_m);
// a linear α_s (slope α0/H) is sampled from the nearest particle of the column by the scene
// path, at most half a cell (dx/2) away, so over a column of height ≤ H the two pressures agree
// to kLinearTol = (ρ_s − ρ_f0) g α0 dx / 2.
#include "catch_compat.hpp"

#include <twophase_sph/scenes/mixture_hydrostatic.hpp>
#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
using sim_t = tps::simulation<2, double, tps::two_phase<>, tps::memory::host>;

tps::scenes::scene<2, double> tank() {
  tps::scenes::tank_geometry<double> g;
  g.dx = 0.01, g.tank_length = 0.2, g.water_length = 0.2, g.water_height = 0.2, g.tank_height = 0.3;
  return tps::scenes::water_column_in_tank<2, double>(g);
}

/// The same scene with α_s filled directly (no pressure), as a user might.
tps::scenes::scene<2, double> filled_directly(tps::scenes::scene<2, double> s) {
  s.pressure.clear();
  s.pressure_rho_f0 = s.pressure_rho_s = 0;
  return s;
}
}  // namespace

TEST_CASE("mixture pressure: a scene filling sediment_fraction directly gets the mixture's hydrostatic pressure",
          "[scenes][two_phase]") {
  sim_t::parameters p;
  p.eos.c0 = 15;
  SECTION("uniform α_s: the same bits as set_sediment") {
    auto s = tank();
    tps::scenes::set_sediment<2, double>(
        s, [](const tps::vec<2, double>&) { return 0.3; }, 1000, 2650);
    const auto a = sim_t::initial_state(s, p), b = sim_t::initial_state(filled_directly(s), p);
    for (int i = 0; i < a.size(); ++i) {
      REQUIRE(a.component<f::density>()[i] == b.component<f::density>()[i]);
      REQUIRE(a.component<f::mass>()[i] == b.component<f::mass>()[i]);
    }
  }
  SECTION("linear α_s: within half a cell of the profile") {
    auto s = tank();
    const double H = 0.2, dx = 0.01, alpha0 = 0.4;
    tps::scenes::set_sediment<2, double>(
        s, [=](const tps::vec<2, double>& x) { return alpha0 * (1 - x[1] / H); }, 1000, 2650);
    const auto direct = tps::scenes::mixture_hydrostatic_pressure(filled_directly(s), 1000, 2650);
    const double kLinearTol = (2650 - 1000) * 9.81 * alpha0 * dx / 2;
    double worst = 0;
    for (std::size_t i = 0; i < direct.size(); ++i) worst = std::max(worst, std::abs(direct[i] - s.pressure[i]));
    CHECK(worst <= kLinearTol);
  }
  SECTION("the water-only pressure would be lower: the mixture pressure is what the state holds") {
    auto s = tank();
    tps::scenes::set_sediment<2, double>(
        s, [](const tps::vec<2, double>&) { return 0.3; }, 1000, 2650);
    auto water = filled_directly(s);
    water.sediment_fraction.clear();
    const auto with = sim_t::initial_state(filled_directly(s), p), without = sim_t::initial_state(water, p);
    int bottom = -1;  // the deepest fluid particle feels the heavier column
    for (int i = 0; i < s.size(); ++i) {
      const auto k = std::size_t(i);
      if (s.kind[k] != std::uint8_t(f::particle_kind::fluid)) continue;
      if (bottom < 0 || s.position[k][1] < s.position[std::size_t(bottom)][1]) bottom = i;
    }
    REQUIRE(bottom >= 0);
    const double rho_f_with = with.component<f::density>()[bottom] / (1 - 0.3);
    CHECK(rho_f_with > without.component<f::density>()[bottom]);
  }
}

TEST_CASE("mixture pressure: the parameters must name the densities the scene's pressure was computed with",
          "[scenes][two_phase]") {
  auto s = tank();
  tps::scenes::set_sediment<2, double>(
      s, [](const tps::vec<2, double>&) { return 0.2; }, 1000, 2650);
  sim_t::parameters p;
  p.eos.c0 = 15;
  p.rho_s = 2500;
  try {
    (void)sim_t::initial_state(s, p);
    FAIL("a grain density other than the scene's was accepted");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("rho_s = 2650") != std::string::npos);
    CHECK(what.find("rho_s = 2500") != std::string::npos);
  }
  p.rho_s = 2650;
  p.eos.rho_f0 = 1025;
  CHECK_THROWS_AS(sim_t::initial_state(s, p), std::invalid_argument);
  p.eos.rho_f0 = 1000;
  CHECK_NOTHROW(sim_t::initial_state(s, p));
}
