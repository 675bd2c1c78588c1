// Validation: 2D dam break against Martin & Moyce (1952), column of width a and height 2a
// (n² = 2, their Table 2; tests/data/martin_moyce_1952_surge_front.csv), T = t √(2g/a), Z = x/a.
//
// What is compared, and why (measured and explained in benchmarks/NOTES.md and the README):
// - the surge-front SPEED dZ/dT, least squares over 1.1 ≤ T ≤ 2.9 (before the front reaches the
//   far wall at Z = 4): Table 2 gives 1.242. Tolerance kSpeedTol = 5 %: the n² = 2 series of
//   the same experiment disagree by up to 8 % on this speed (Table 2: 1.242; the two series
//   digitised from the paper's Figure 3: 1.139 and 1.165, three points each in the window), so
//   5 % of the best-resolved series is within the experimental uncertainty, while the front
//   itself is resolved to ±dx/2 (±0.025 in Z at a/dx = 20 over a fitted rise of ≈ 2: 1.3 %).
//   The finer run must be closer.
// - the front POSITION at every tabulated T ≤ 2.9: |Z_SPH − Z_exp| ≤ kPositionTol = 0.3. The model
//   releases the column instantly; the experiment's release took a finite time, which shows as a
//   constant lead of the simulated front (measured 0.23 in Z, i.e. ΔT ≈ 0.19 or 16 ms for a =
//   0.146 m) while the speeds agree. 0.3 bounds a release delay of ΔT = 0.24 at the measured speed.
// Resolutions: a/dx = 20 and 40 (Koshizuka & Oka's tank: a = 0.146 m, tank 0.584 m).
#include "catch_compat.hpp"
#include "validation_support.hpp"

#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>
#include <twophase_sph/simulation.hpp>

#include <cmath>
#include <vector>

namespace test_dam_break_2d {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;

namespace {
constexpr double kSpeedTol = 0.05;
constexpr double kPositionTol = 0.3;
constexpr double a = 0.146, g = 9.81;

struct front_series {
  std::vector<double> T, Z;
};

template <class physics = tps::single_phase<>>
front_series run(int particles_per_a) {
  using sim_t = tps::simulation<2, double, physics>;
  tps::scenes::tank_geometry<double> geo;
  geo.dx = a / particles_per_a;
  geo.water_length = a, geo.water_height = 2 * a, geo.tank_length = 4 * a, geo.tank_height = 4 * a;
  typename sim_t::parameters p;
  p.eos.c0 = 10 * std::sqrt(2 * g * 2 * a);
  p.viscosity.alpha = 0.1;
  sim_t sim(tps::scenes::water_column_in_tank<2, double>(geo), p);
  front_series s;
  const double scale = std::sqrt(2 * g / a), t_end = 2.95 / scale;
  double next = 0;
  sim.run_until(t_end, [&](const sim_t& m) {
    if (m.time() >= next) {
      s.T.push_back(m.time() * scale);
      s.Z.push_back(m.observe().front / a);
      next += 0.02 / scale;
    }
  });
  return s;
}
}  // namespace

TEST_CASE("2D dam break: surge front against Martin & Moyce (1952), two resolutions", "[validation][dam_break]") {
  std::vector<double> T_exp, Z_exp;
  for (const auto& r : tps_test::read_data_csv("martin_moyce_1952_surge_front.csv"))
    if (r[0] == "mm1952_table2_n2_2_a2.25in") T_exp.push_back(std::stod(r[3])), Z_exp.push_back(std::stod(r[4]));
  REQUIRE(T_exp.size() == 15);
  const double speed_exp = tps_test::fit_line(T_exp, Z_exp, 1.1, 2.9).first;

  double speed_error[2];
  int k = 0;
  for (int per_a : {20, 40}) {
    const auto s = run(per_a);
    const double speed = tps_test::fit_line(s.T, s.Z, 1.1, 2.9).first;
    speed_error[k++] = std::abs(speed - speed_exp) / speed_exp;
    INFO("a/dx = " << per_a << ": front speed dZ/dT = " << speed << ", experiment " << speed_exp);
    CHECK(std::abs(speed - speed_exp) <= kSpeedTol * speed_exp);
    for (std::size_t i = 0; i < T_exp.size(); ++i) {
      if (T_exp[i] > 2.9) continue;
      double z = 0;
      REQUIRE(tps_test::interpolate(s.T, s.Z, T_exp[i], z));
      INFO("T = " << T_exp[i] << ": Z_SPH = " << z << ", Z_exp = " << Z_exp[i]);
      CHECK(std::abs(z - Z_exp[i]) <= kPositionTol);
    }
  }
  INFO("relative speed errors: a/dx 20 " << speed_error[0] << ", a/dx 40 " << speed_error[1]);
  CHECK(speed_error[1] < speed_error[0]);
}

TEST_CASE("2D dam break with the symplectic integrator, SPS and Molteni δ-SPH", "[validation][dam_break]") {
  // The same speed criterion at a/dx = 20 for the other policies (the physics is the same).
  std::vector<double> T_exp, Z_exp;
  for (const auto& r : tps_test::read_data_csv("martin_moyce_1952_surge_front.csv"))
    if (r[0] == "mm1952_table2_n2_2_a2.25in") T_exp.push_back(std::stod(r[3])), Z_exp.push_back(std::stod(r[4]));
  const double speed_exp = tps_test::fit_line(T_exp, Z_exp, 1.1, 2.9).first;
  namespace c = tps::closures;
  const auto symplectic = run<tps::single_phase<tps::integrator<tps::integrators::symplectic>>>(20);
  const auto sps =
      run<tps::single_phase<tps::turbulence<c::smagorinsky_sps>, tps::density_diffusion<c::delta_sph_molteni>>>(20);
  for (const auto* s : {&symplectic, &sps}) {
    const double speed = tps_test::fit_line(s->T, s->Z, 1.1, 2.9).first;
    INFO("front speed " << speed << ", experiment " << speed_exp);
    CHECK(std::abs(speed - speed_exp) <= kSpeedTol * speed_exp);
  }
}

}  // namespace test_dam_break_2d
