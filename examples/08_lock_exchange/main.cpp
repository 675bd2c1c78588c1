// 08_lock_exchange: a particle-laden lock-exchange gravity current (2-D). A tank filled with
// still water, a lock of sediment-water mixture (α_s = --alpha-lock) at the x = 0 end released at
// rest; the mixture slumps along the bottom as a gravity current. For a full-depth Boussinesq lock
// the front speed is U ≈ ½ √(g′H) (Shin, Dalziel & Linden 2004), g′ = g α_s (ρ_s − ρ_f)/ρ_f.
//
// Prints and writes into --out/front.csv: t, front position (largest x of a fluid particle in the
// bottom quarter with α_s ≥ ½ α_lock), largest speed; at the end the front speed of the slumping
// phase (a least-squares line through the front positions between --fit-from and --t-end) and
// its Froude number U/√(g′H).
// --hydrostatic-reference 0 shows why the two-phase parameters have that switch: without it the
// particle lattice, stiffened by the hydrostatic pressure, holds the lock's small baroclinic
// stress and the front creeps at Fr ≈ 0.02–0.04 (operators/two_phase_rates.hpp).
#include "../common/cli.hpp"

#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
using Real = float;
using physics = tps::two_phase<>;
using sim_t = tps::simulation<2, Real, physics>;

double front_position(const sim_t::host_set& h, double alpha_threshold, double z_max) {
  double front = 0;
  for (int i = 0; i < h.size(); ++i) {
    if (h.component<f::kind>()[i] != 0) continue;
    if (h.component<f::position>(1)[i] > z_max) continue;
    if (h.component<f::sediment_fraction>()[i] >= alpha_threshold) front = std::max(front, double(h.component<f::position>(0)[i]));
  }
  return front;
}
double largest_speed(const sim_t::host_set& h) {
  double u = 0;
  for (int i = 0; i < h.size(); ++i) {
    if (h.component<f::kind>()[i] != 0) continue;
    const double ux = h.component<f::velocity>(0)[i], uz = h.component<f::velocity>(1)[i];
    u = std::max(u, std::sqrt(ux * ux + uz * uz));
  }
  return u;
}
}  // namespace

int main(int argc, char** argv) try {
  double dx = 0.01, t_end = 2.0, fit_from = 0.5, h_over_dx = 1.3, alpha_lock = 0.02, omega_s = 1e-3, visc = 0.01;
  double reference = 1, length = 1.0, depth = 0.2, lock_length = 0.2, rho_s = 2650;
  std::string out = "results/lock_exchange";
  examples::cli cli("lock_exchange", "a particle-laden lock-exchange gravity current in a tank (2-D)");
  cli.real("dx", dx, 2e-3, 0.05, "particle spacing (m)");
  cli.real("t-end", t_end, 0.0, 60.0, "simulated time (s)");
  cli.real("fit-from", fit_from, 0.0, 60.0, "start of the front-speed fit (s)");
  cli.real("alpha-lock", alpha_lock, 1e-4, 0.5, "sediment fraction in the lock");
  cli.real("omega-s", omega_s, 1e-6, 1.0, "settling velocity (m/s)");
  cli.real("rho-s", rho_s, 1001.0, 8000.0, "grain density (kg/m3)");
  cli.real("h-over-dx", h_over_dx, 1.0, 3.0, "smoothing length over spacing");
  cli.real("alpha", visc, 0.0, 1.0, "artificial viscosity coefficient");
  cli.real("length", length, 0.1, 10.0, "tank length (m)");
  cli.real("depth", depth, 0.02, 2.0, "water depth (m)");
  cli.real("lock-length", lock_length, 0.01, 5.0, "lock length (m)");
  cli.real("hydrostatic-reference", reference, 0, 1,
           "1: clear-water hydrostatic pressure out of the pressure sums (two_phase_parameters), 0: off");
  cli.text("out", out, "output folder");
  cli.parse(argc, argv);

  tps::scenes::tank_geometry<Real> g;
  g.tank_length = Real(length), g.tank_height = Real(depth), g.water_length = Real(length), g.water_height = Real(depth);
  g.dx = Real(dx);
  auto scene = tps::scenes::water_column_in_tank<2, Real>(g);
  const double rho_f = 1000;
  tps::scenes::set_sediment<2, Real>(
      scene, [=](const tps::vec<2, Real>& x) { return double(x[0]) < lock_length ? alpha_lock : 0.0; }, rho_f, rho_s);
  sim_t::parameters p;
  p.h_over_dx = Real(h_over_dx);
  p.eos.c0 = Real(10 * std::sqrt(9.81 * depth));
  p.rho_s = Real(rho_s);
  p.drag.omega_s = Real(omega_s);
  p.viscosity.alpha = Real(visc);
  p.hydrostatic_reference = reference > 0;
  sim_t sim(scene, p);
  const double g_reduced = 9.81 * alpha_lock * (rho_s - rho_f) / rho_f, u_ref = std::sqrt(g_reduced * depth);
  std::cout << "lock_exchange: " << scene.size() << " particles, dx " << dx << " m, alpha_lock " << alpha_lock
            << ", g' " << g_reduced << " m/s2, sqrt(g'H) " << u_ref << " m/s\n";
  std::filesystem::create_directories(out);
  std::ofstream csv(std::filesystem::path(out) / "front.csv");
  csv << "t,front_x,max_speed\n";
  std::vector<double> T, X;
  double next = 0;
  sim.run_until(Real(t_end), [&](const sim_t& s) {
    if (s.time() + 1e-9 < next) return;
    const auto h = s.host_copy();
    const double xf = front_position(h, 0.5 * alpha_lock, 0.25 * depth), um = largest_speed(h);
    csv << s.time() << ',' << xf << ',' << um << '\n';
    std::cout << "t " << s.time() << "  front " << xf << "  max|u| " << um << std::endl;
    T.push_back(s.time()), X.push_back(xf);
    next += 0.1;
  });
  double st = 0, sx = 0, stt = 0, stx = 0;
  int n = 0;
  for (std::size_t i = 0; i < T.size(); ++i)
    if (T[i] >= fit_from) st += T[i], sx += X[i], stt += T[i] * T[i], stx += T[i] * X[i], ++n;
  if (n >= 2) {
    const double u = (n * stx - st * sx) / (n * stt - st * st);
    std::cout << "front speed " << u << " m/s over t in [" << fit_from << ", " << t_end << "], Fr = U/sqrt(g'H) "
              << u / u_ref << "\n";
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "lock_exchange: " << e.what() << "\n";
  return 1;
}
