// 05_settling_column: settling of natural sand in still water (the 1-D test of Shi & Yu (2017, SPHERIC talk)) in a 2-D
// column periodic in x, against the exact solution by characteristics of the Kynch form C
// (the form the model solves; tests/validation/test_settling_column.cpp).
//
// Writes into --out:
//   profiles.csv     t, z, alpha_s (bin mean of the particles, bins of one spacing), the exact
//                    forms A, B, C at (z, t) where the smooth solution exists (else empty)
//   profiles.png     α_s against z at every output time (simulation dark, form C light)
//   summary.json     parameters, particles, steps, wall time, L1 error against form C per time
// Parameters: --alpha0, --omega-s (or --grain-size with Cheng's formula), --rho-s, --dx,
// --times (comma-separated output times, s), --c0, --out. Progress is printed on long runs.
#include "../common/cli.hpp"

#include <twophase_sph/closures/sediment/hindered_settling.hpp>
#include <twophase_sph/io/png_writer.hpp>
#include <twophase_sph/io/progress.hpp>
#include <twophase_sph/io/scatter_plot.hpp>
#include <twophase_sph/reference/settling_characteristics.hpp>
#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/two_phase_simulation.hpp>


#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;
using tps::reference::settling_form;

int main(int argc, char** argv) try {
  tps::scenes::settling_column_geometry g;
  double omega = 0.1, grain = 0, c0 = 15, alpha_visc = 0.05;
  std::string times_text = "0,0.4,0.8", out = "results/settling_column";
  examples::cli cli("settling_column", "1-D settling of sand in still water against the exact Kynch solution");
  cli.real("alpha0", g.alpha0, 0.0, 0.59, "peak sediment fraction of the initial bump");
  cli.real("omega-s", omega, 0.0, 1.0, "single-grain settling velocity (m/s); 0: from --grain-size");
  cli.real("grain-size", grain, 0.0, 5e-3, "grain diameter (m), used when --omega-s is 0 (Cheng 1997)");
  cli.real("rho-s", g.rho_s, 1001.0, 8000.0, "grain density (kg/m3)");
  cli.real("dx", g.dx, 1e-3, 0.05, "particle spacing (m)");
  cli.real("c0", c0, 1.0, 200.0, "numerical sound speed (m/s)");
  cli.real("alpha", alpha_visc, 0.0, 1.0, "artificial viscosity coefficient");
  cli.text("times", times_text, "output times (s), comma-separated");
  cli.text("out", out, "output folder");
  cli.parse(argc, argv);
  if (omega == 0) {
    if (!(grain > 0)) throw std::invalid_argument("give --omega-s > 0 or --grain-size > 0");
    omega = tps::closures::settling_velocity_cheng(grain, g.rho_s);
  }
  std::vector<double> times;
  {
    std::stringstream ss(times_text);
    for (std::string item; std::getline(ss, item, ',');) times.push_back(std::stod(item));
  }
  using sim_t = tps::simulation<2, double, tps::two_phase<>>;
  sim_t::parameters p;
  p.eos.c0 = c0;
  p.rho_s = g.rho_s;
  p.drag.omega_s = omega;
  p.viscosity.alpha = alpha_visc;
  p.held_axes = 1;  // the 1-D problem (see two_phase_parameters::held_axes)
  const auto scene = tps::scenes::settling_column_2d<double>(g);
  sim_t sim(scene, p);
  const std::filesystem::path dir(out);
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "profiles.csv");
  csv << "t,z,alpha_s,form_A,form_B,form_C\n";
  std::cout << "settling_column: " << scene.size() << " particles, dx = " << g.dx << " m, alpha0 = " << g.alpha0
            << ", omega_s = " << omega << " m/s on " << tps::device_name() << "\n";
  tps::io::progress_reporter progress(scene.size(), times.empty() ? 0.0 : times.back());
  std::vector<double> pz, pa, pv, l1;
  const double L = 0.4;
  for (std::size_t k = 0; k < times.size(); ++k) {
    sim.run_until(times[k], [&](const sim_t& s) { progress.update(s.time(), s.step_count(), s.last_dt()); });
    const auto h = sim.host_copy();
    const int bins = int(g.height / g.dx);
    std::vector<double> sum(bins, 0), zs(bins, 0);
    std::vector<int> cnt(bins, 0);
    for (int i = 0; i < h.size(); ++i) {
      if (h.component<f::kind>()[i] != 0) continue;
      const double z = h.component<f::position>(1)[i];
      const int b = std::min(bins - 1, std::max(0, int(z / g.dx)));
      sum[b] += h.component<f::sediment_fraction>()[i], zs[b] += z, ++cnt[b];
    }
    const double tau = sim.time() * omega / L;
    double err = 0, mass = g.alpha0 * L / 2;
    for (int b = 0; b < bins; ++b) {
      if (!cnt[b]) continue;
      const double z = zs[b] / cnt[b], a = sum[b] / cnt[b];
      csv << sim.time() << ',' << z << ',' << a;
      for (auto form : {settling_form::A, settling_form::B, settling_form::C}) {
        csv << ',';
        try {
          const double e = tps::reference::settling_fraction(form, z / L, tau, g.alpha0);
          csv << e;
          if (form == settling_form::C) err += std::abs(a - e) * g.dx;
        } catch (const std::domain_error&) {  // past breaking or bed contact: no smooth solution
        }
      }
      csv << '\n';
      pz.push_back(z), pa.push_back(a), pv.push_back(0.1 + 0.8 * double(k) / std::max<std::size_t>(1, times.size() - 1));
      try {
        pz.push_back(z), pa.push_back(tps::reference::settling_fraction(settling_form::C, z / L, tau, g.alpha0)), pv.push_back(-1);
      } catch (const std::domain_error&) {
        pz.pop_back();
      }
    }
    l1.push_back(err / mass);
    std::cout << "  t = " << sim.time() << " s: relative L1 against form C " << l1.back() << "\n";
  }
  progress.update(sim.time(), sim.step_count(), sim.last_dt(), true);
  tps::io::scatter_plot_options o;
  o.title = "alpha_s against z  (dark: model at each time, light: Kynch form C)";
  o.x_min = 0, o.x_max = g.height, o.y_min = 0, o.y_max = 1.2 * g.alpha0;
  o.marker_radius = 2;
  o.value_min = 0, o.value_max = 1;
  o.equal_axes = false;
  tps::io::write_png(dir / "profiles.png", tps::io::scatter_plot(pz, pa, pv, o));
  std::ofstream js(dir / "summary.json");
  js << "{\n  \"particles\": " << scene.size() << ",\n  \"dx\": " << g.dx << ",\n  \"alpha0\": " << g.alpha0
     << ",\n  \"omega_s\": " << omega << ",\n  \"steps\": " << sim.step_count() << ",\n  \"wall_seconds\": "
     << progress.wall_seconds() << ",\n  \"l1_form_C\": [";
  for (std::size_t k = 0; k < l1.size(); ++k) js << (k ? ", " : "") << l1[k];
  js << "]\n}\n";
  std::cout << "wrote profiles.csv, profiles.png, summary.json in " << dir.string() << "\n";
  return 0;
} catch (const std::exception& e) {
  std::cerr << "settling_column: error: " << e.what() << "\n";
  return 2;
}
