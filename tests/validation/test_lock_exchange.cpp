// Validation: a dilute particle-laden lock exchange (full depth, free surface) slumps at the
// Froude number of a Boussinesq gravity current.
//
// Set-up: a 1.0 × 0.2 m tank filled with still water (free surface at H = 0.2 m), a lock
// x < 0.2 m of α_s = 0.02 natural sand (ρ_s 2650, ω_s 1e-3 m/s), released at rest; default
// closures (two_phase<>), c0 = 10 √(gH), artificial viscosity 0.01, h/dx 1.3, and the
// hydrostatic reference on (two_phase_parameters::hydrostatic_reference). The mixture is
// 3.3 % heavier than the water: g′ = g α_s (ρ_s − ρ_f)/ρ_f = 0.324 m/s², √(g′H) = 0.254 m/s.
//
// Reference: a full-depth Boussinesq lock release runs at constant speed during the slumping
// phase (several lock lengths) with Fr = U/√(g′H) = ½ (Benjamin's energy-conserving current;
// Shin, Dalziel & Linden 2004, J. Fluid Mech. 521: theory ½, laboratory 0.4–0.5).
//
// Measured: the front x_f(t) is the largest x of a fluid particle in the bottom quarter with
// α_s ≥ ½ α_lock; U is the least-squares slope of x_f over kFitStart ≤ t ≤ kFitEnd (after the
// release has accelerated the current, before the coarse head dilutes: at H/dx = 10 it is five
// particles tall and the front slows after ~1.3 s).
// Tolerance: Fr in [kFrMin, kFrMax] = [0.4, 0.65]. Lower end: the laboratory range starts at
// 0.4, and the current's Reynolds number U H/ν (ν ≈ α c0 h/8 ≈ 5e-4 m²/s of the artificial
// viscosity) is ~60, where viscous drag lowers Fr below the inviscid ½. Upper end: ½ plus the
// front's measuring error: it is known to ±dx/2 at each end of a 0.8 s window, ±0.025 m/s
// or ±0.1 in Fr for two points, less for a fitted line; 0.65 leaves that margin above ½.
// Measured: Fr 0.574 (H/dx 10) and 0.498 (H/dx 20). After ~1.2 s the front slows (Fr ≈ 0.35 over
// 1.5–3 s at H/dx 20), earlier than the constant-speed slumping of the laboratory: not asserted.
// Without the hydrostatic reference the same lock creeps at Fr ≈ 0.02–0.04 (the lattice held by
// the hydrostatic pressure, operators/two_phase_rates.hpp): far below the range.
// Also: Σ V_s conserved to kVolumeTol = 1e-12 (round-off over ~3·10³ steps, double), and the
// largest speed stays below √(g′H) (a current and its return flow move at ~½ √(g′H) each).
#include "catch_compat.hpp"

#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
constexpr double kH = 0.2, kLength = 1.0, kLock = 0.2, kAlphaLock = 0.02, kRhoS = 2650, kRhoF = 1000, kG = 9.81;
constexpr double kFitStart = 0.4, kFitEnd = 1.2, kFrMin = 0.4, kFrMax = 0.65, kVolumeTol = 1e-12;

struct lock_result {
  double froude = 0, speed = 0, max_speed = 0, volume_drift = 0;
};

template <class Host>
double front_position(const Host& h) {
  double front = 0;
  for (int i = 0; i < h.size(); ++i) {
    if (h.template component<f::kind>()[i] != std::uint8_t(f::particle_kind::fluid)) continue;
    if (h.template component<f::position>(1)[i] > 0.25 * kH) continue;
    if (h.template component<f::sediment_fraction>()[i] >= 0.5 * kAlphaLock)
      front = std::max(front, double(h.template component<f::position>(0)[i]));
  }
  return front;
}

lock_result lock_exchange(double dx, bool hydrostatic_reference) {
  using sim_t = tps::simulation<2, double, tps::two_phase<>, tps::memory::device>;
  tps::scenes::tank_geometry<double> g;
  g.tank_length = kLength, g.tank_height = kH, g.water_length = kLength, g.water_height = kH, g.dx = dx;
  auto scene = tps::scenes::water_column_in_tank<2, double>(g);
  tps::scenes::set_sediment<2, double>(
      scene, [](const tps::vec<2, double>& x) { return x[0] < kLock ? kAlphaLock : 0.0; }, kRhoF, kRhoS);
  sim_t::parameters p;
  p.eos.c0 = 10 * std::sqrt(kG * kH);
  p.rho_s = kRhoS;
  p.drag.omega_s = 1e-3;
  p.viscosity.alpha = 0.01;
  p.hydrostatic_reference = hydrostatic_reference;
  sim_t sim(scene, p);
  const double v0 = sim.observe().sediment_volume;
  const double u_ref = std::sqrt(kG * kAlphaLock * (kRhoS - kRhoF) / kRhoF * kH);
  lock_result r;
  std::vector<double> t, x;
  double next = kFitStart;
  sim.run_until(kFitEnd + 1e-9, [&](const sim_t& s) {
    const auto o = s.observe();
    r.volume_drift = std::max(r.volume_drift, std::abs(o.sediment_volume / v0 - 1));
    if (s.time() + 1e-9 < next) return;
    const auto h = s.host_copy();
    for (int i = 0; i < h.size(); ++i) {
      if (h.template component<f::kind>()[i] != std::uint8_t(f::particle_kind::fluid)) continue;
      const double ux = h.template component<f::velocity>(0)[i], uz = h.template component<f::velocity>(1)[i];
      r.max_speed = std::max(r.max_speed, std::sqrt(ux * ux + uz * uz));
    }
    t.push_back(s.time()), x.push_back(front_position(h));
    next += 0.1;
  });
  const double n = double(t.size());
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (std::size_t i = 0; i < t.size(); ++i) st += t[i], sx += x[i], stt += t[i] * t[i], stx += t[i] * x[i];
  r.speed = (n * stx - st * sx) / (n * stt - st * st);
  r.froude = r.speed / u_ref;
  std::printf(
      "lock exchange dx=%.3f reference=%d: front %.3f -> %.3f m over t %.2f -> %.2f s, U = %.4f m/s, "
      "Fr = %.3f, max speed %.3f m/s (sqrt(g'H) %.3f), volume drift %.1e\n",
      dx, int(hydrostatic_reference), x.front(), x.back(), t.front(), t.back(), r.speed, r.froude, r.max_speed, u_ref,
      r.volume_drift);
  CHECK(r.volume_drift <= kVolumeTol);
  CHECK(r.max_speed < u_ref);
  return r;
}
}  // namespace

TEST_CASE("dilute lock exchange slumps at Fr of a Boussinesq current, H/dx = 10", "[validation][two_phase][lock]") {
  const auto r = lock_exchange(kH / 10, true);
  CHECK(r.froude >= kFrMin);
  CHECK(r.froude <= kFrMax);
}

TEST_CASE("dilute lock exchange slumps at Fr of a Boussinesq current, H/dx = 20",
          "[validation][two_phase][lock][full]") {
  const auto r = lock_exchange(kH / 20, true);
  CHECK(r.froude >= kFrMin);
  CHECK(r.froude <= kFrMax);
}
