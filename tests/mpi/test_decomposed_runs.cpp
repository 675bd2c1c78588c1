// Decomposed runs (run under mpiexec with 1, 2, 3 and 4 ranks) against the single-process run.
//
// - With params.order_ties_by_id on in both runs, particles of one cell are visited in id
//   order whatever the split, every pair sum runs in the same order and Δt is a maximum over
//   ranks (exact), so the decomposed state equals the single-process state bit for bit: every
//   component of every field of every particle is compared byte for byte.
// - With the default order (ties kept in arrival order) one rank is today's run bit for bit;
//   several ranks differ by summation order only: positions within kRoundOffTol = 1e-9 dx after
//   150 double-precision steps, the tolerance of the backend-equality test (round-off of 1e-16
//   amplified by far less than 10^6 in 150 steps of a dam break).
// - No particle is lost or duplicated (ids 0 … N-1 once each), particles do cross borders
//   (migrations counted), water mass and sediment volume are conserved to round-off
//   (kConservationTol = 1e-12 relative: sums of N ≈ 10^3 doubles in another order).
#include "catch_compat.hpp"

#include <twophase_sph/mpi/distributed_simulation.hpp>
#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>
#include <twophase_sph/simulation.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <mpi.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace test_decomposed_runs {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
constexpr double kRoundOffTol = 1e-9, kConservationTol = 1e-12;
constexpr int kSteps = 150;          // steps of the round-off comparison and the settling column
constexpr int kDamBreakSteps = 600;  // about 0.08 s: the front has run past several slab borders

using water = tps::single_phase<tps::density_filter<tps::filters::shepard>>;
using water_sim = tps::simulation<2, double, water, tps::memory::device>;
using water_dsim = tps::mpi::distributed_simulation<2, double, water, tps::memory::device>;
using sand_sim = tps::simulation<2, double, tps::two_phase<>, tps::memory::device>;
using sand_dsim = tps::mpi::distributed_simulation<2, double, tps::two_phase<>, tps::memory::device>;

tps::scenes::scene<2, double> small_dam_break() {
  tps::scenes::tank_geometry<double> geo;
  geo.dx = 0.146 / 12;
  return tps::scenes::water_column_in_tank<2, double>(geo);
}
water_sim::parameters water_params(bool ties_by_id) {
  water_sim::parameters p;
  p.eos.c0 = 10 * std::sqrt(2 * 9.81 * 0.292);
  p.filter_period = 7;
  p.order_ties_by_id = ties_by_id;
  return p;
}

tps::scenes::scene<2, double> settling_column() {
  tps::scenes::settling_column_geometry g;
  g.dx = 0.02;
  return tps::scenes::settling_column_2d<double>(g);
}
sand_sim::parameters sand_params() {
  sand_sim::parameters p;
  p.eos.c0 = 15;
  p.drag.omega_s = 0.1;
  p.viscosity.alpha = 0.05;
  p.held_axes = 1;
  p.order_ties_by_id = true;
  return p;
}

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}
bool is_root() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r == 0;
}

/// The host copy of a single-process run's particles, sorted by id.
template <class Sim>
typename Sim::host_set sorted_by_id(const Sim& sim) {
  auto h = sim.host_copy();
  const auto& id = h.template component<f::id>();
  thrust::host_vector<std::uint32_t> perm(std::size_t(h.size()));
  for (int i = 0; i < h.size(); ++i) perm[id[std::size_t(i)]] = std::uint32_t(i);
  h.reorder(perm);
  return h;
}

/// "" when every component of every field holds the same bytes in a and b; else the first
/// difference (component number, particle, values as bytes differ).
template <class Set>
std::string first_difference(const Set& a, const Set& b) {
  if (a.size() != b.size()) return "sizes differ: " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
  std::vector<std::pair<const char*, std::size_t>> ca, cb;  // bytes and element size of each component
  a.for_each_component([&](const auto& v) {
    ca.emplace_back(reinterpret_cast<const char*>(thrust::raw_pointer_cast(v.data())), sizeof(v[0]));
  });
  b.for_each_component([&](const auto& v) {
    cb.emplace_back(reinterpret_cast<const char*>(thrust::raw_pointer_cast(v.data())), sizeof(v[0]));
  });
  for (std::size_t c = 0; c < ca.size(); ++c)
    for (int i = 0; i < a.size(); ++i)
      if (std::memcmp(ca[c].first + i * ca[c].second, cb[c].first + i * cb[c].second, ca[c].second) != 0)
        return "component " + std::to_string(c) + " of particle id " + std::to_string(i) + " differs";
  return "";
}

/// Ids of a gathered set (sorted by id) are exactly 0 … n-1.
template <class Set>
bool ids_are_each_once(const Set& h, int n) {
  if (h.size() != n) return false;
  for (int i = 0; i < n; ++i)
    if (h.template component<f::id>()[std::size_t(i)] != std::uint32_t(i)) return false;
  return true;
}
}  // namespace

TEST_CASE("a decomposed 2D dam break equals the single-process run bit for bit", "[mpi][dam_break]") {
  const auto scene = small_dam_break();
  const auto p = water_params(true);
  tps::mpi::decomposition_options o;
  o.rebalance_every = 40;  // the front moves: rebalancing moves borders, which must not matter
  water_dsim d(MPI_COMM_WORLD, scene, p, o);
  const double mass0 = d.observe().mass;
  for (int i = 0; i < kDamBreakSteps; ++i) d.step();
  const auto mass = d.observe().mass;
  const long migrated = d.migrated_total();
  const auto all = d.gather();
  const long ghosts = d.local().particles().size() - d.owned_count();
  std::printf("rank %d of %d: %d owned, %ld ghosts; %ld particles migrated over all ranks by t = %.4f s\n", d.rank(),
              d.ranks(), d.owned_count(), ghosts, migrated, double(d.time()));
  INFO("ranks " << world_size() << ", particles migrated " << migrated << ", time " << d.time());
  CHECK(std::abs(mass / mass0 - 1) <= kConservationTol);
  if (world_size() > 1) CHECK(migrated > 0);
  if (is_root()) {
    water_sim ref(scene, p);
    for (int i = 0; i < kDamBreakSteps; ++i) ref.step();
    CHECK(d.time() == ref.time());
    CHECK(ids_are_each_once(all, scene.size()));
    CHECK(first_difference(all, sorted_by_id(ref)) == "");
  }
}

TEST_CASE("with the default order one rank is today's run and several differ by round-off", "[mpi][dam_break]") {
  const auto scene = small_dam_break();
  const auto p = water_params(false);
  water_dsim d(MPI_COMM_WORLD, scene, p);
  for (int i = 0; i < kSteps; ++i) d.step();
  const auto all = d.gather();
  if (!is_root()) return;
  water_sim ref(scene, p);
  for (int i = 0; i < kSteps; ++i) ref.step();
  const auto want = sorted_by_id(ref);
  REQUIRE(ids_are_each_once(all, scene.size()));
  if (world_size() == 1) {
    CHECK(first_difference(all, want) == "");
  } else {
    double worst = 0;
    for (int d2 = 0; d2 < 2; ++d2)
      for (int i = 0; i < all.size(); ++i)
        worst = std::max(worst, std::abs(all.component<f::position>(d2)[std::size_t(i)] -
                                         want.component<f::position>(d2)[std::size_t(i)]));
    INFO("largest position difference " << worst << " m, dx " << scene.dx);
    CHECK(worst <= kRoundOffTol * scene.dx);
  }
}

namespace {
/// Every particle of a decomposed run after `steps` steps, on rank 0 (sorted by id), with the
/// exchange overlapped with the interior work or not; `overlapped` gets this rank's count of
/// overlapped exchanges.
template <class DSim, class Scene, class Params>
typename DSim::host_set run_decomposed(const Scene& scene, const Params& p, bool overlap, int steps, long& overlapped) {
  tps::mpi::decomposition_options o;
  o.overlap = overlap;
  DSim d(MPI_COMM_WORLD, scene, p, o);
  for (int i = 0; i < steps; ++i) d.step();
  overlapped = d.overlapped_exchanges();
  std::printf("rank %d of %d, overlap %s: %ld overlapped exchanges, interior share %.2f\n", d.rank(), d.ranks(),
              overlap ? "on" : "off", overlapped, d.interior_share());
  return d.gather();
}

/// Runs with the exchange overlapped with the interior work and without: rank 0 checks that both
/// give the same particles bit for bit, every rank that both evaluations of every step overlapped
/// when there are several ranks, and none when overlap is off.
template <class DSim, class Scene, class Params>
void check_overlap_changes_nothing(const Scene& scene, const Params& p) {
  long with = 0, without = 0;
  const auto a = run_decomposed<DSim>(scene, p, true, kSteps, with);
  const auto b = run_decomposed<DSim>(scene, p, false, kSteps, without);
  CHECK(without == 0);
  CHECK(with == (world_size() > 1 ? 2 * kSteps : 0));
  if (is_root()) {
    REQUIRE(ids_are_each_once(a, scene.size()));
    CHECK(first_difference(a, b) == "");
  }
}
}  // namespace

// Overlap on and off must agree bit for bit with the default order too (not only with ties by
// id): the owned particles keep their order and every cell lists the same particles in the
// same order either way. Both physics here have a stress pass (SPS; two-phase contact pressure
// and damped Smagorinsky), the deepest case: interior two rings, ghosts two supports deep.
TEST_CASE("overlapping the halo exchange with the interior changes no bit of the result", "[mpi][overlap]") {
  SECTION("water with SPS turbulence, dam break") {
    using sps_water = tps::single_phase<tps::turbulence<tps::closures::smagorinsky_sps>>;
    using dsim = tps::mpi::distributed_simulation<2, double, sps_water, tps::memory::device>;
    const auto scene = small_dam_break();
    dsim::parameters p;
    p.eos.c0 = 10 * std::sqrt(2 * 9.81 * 0.292);
    check_overlap_changes_nothing<dsim>(scene, p);
  }
  SECTION("two-phase settling column with a stress pass") {
    using physics = tps::two_phase<tps::sediment_pressure<tps::closures::contact_pressure>,
                                   tps::turbulence<tps::closures::damped_smagorinsky>>;
    using dsim = tps::mpi::distributed_simulation<2, double, physics, tps::memory::device>;
    const auto scene = settling_column();
    auto p = typename dsim::parameters{};
    p.eos.c0 = 15;
    p.drag.omega_s = 0.1;
    p.viscosity.alpha = 0.05;
    p.held_axes = 1;
    check_overlap_changes_nothing<dsim>(scene, p);
  }
}

// Slabs along a periodic axis: a rank's ghosts come from both ends (with two ranks, from the
// same rank on both sides), the interior test wraps, and particles migrate through the wrap.
TEST_CASE("a periodic channel split along its periodic axis equals the single-process run", "[mpi][periodic]") {
  using physics = tps::single_phase<tps::viscosity<tps::closures::laminar_morris>>;
  using sim_t = tps::simulation<2, double, physics, tps::memory::device>;
  using dsim = tps::mpi::distributed_simulation<2, double, physics, tps::memory::device>;
  // the water starts as a plug at U0 (Mach 0.1) that the walls and the body force then shape
  const double L = 1e-3, nu = 1e-6, F = 1.0, dx = L / 20, U0 = 0.5;
  auto scene = tps::scenes::poiseuille_channel_2d<double>(L, 40 * dx, dx);  // 15 cell columns
  REQUIRE(scene.box.periodic[0]);
  for (int i = 0; i < scene.size(); ++i)
    if (scene.kind[std::size_t(i)] == 0) scene.velocity[std::size_t(i)] = tps::vec<2, double>(U0, 0);
  sim_t::parameters p;
  p.viscosity.nu = nu;
  p.body_force = tps::vec<2, double>(F, 0);
  p.eos.c0 = 10 * U0;
  p.order_ties_by_id = true;
  // Δt ≈ 0.2 h / (c0 + U0): 300 steps move the plug about 300 · 0.2 · 1.3 dx / 11 ≈ 7 dx, more
  // than two cell columns, through slab borders and, for the last slab, through the wrap
  const int steps = 300;
  for (const bool overlap : {true, false}) {
    INFO("overlap " << overlap);
    tps::mpi::decomposition_options o;
    o.axis = 0;
    o.overlap = overlap;
    dsim d(MPI_COMM_WORLD, scene, p, o);
    const double mass0 = d.observe().mass;
    for (int i = 0; i < steps; ++i) d.step();
    CHECK(std::abs(d.observe().mass / mass0 - 1) <= kConservationTol);
    const long migrated = d.migrated_total();
    if (world_size() > 1) CHECK(migrated > 0);
    const auto all = d.gather();
    if (is_root()) {
      sim_t ref(scene, p);
      for (int i = 0; i < steps; ++i) ref.step();
      CHECK(d.time() == ref.time());
      REQUIRE(ids_are_each_once(all, scene.size()));
      CHECK(first_difference(all, sorted_by_id(ref)) == "");
    }
  }
}

TEST_CASE("a decomposed settling column equals the single-process run and keeps its sediment", "[mpi][settling]") {
  const auto scene = settling_column();
  const auto p = sand_params();
  sand_dsim d(MPI_COMM_WORLD, scene, p);
  REQUIRE(d.decomposition().axis() == 1);  // the column is tall: slabs are stacked vertically
  const auto o0 = d.observe();
  double drift = 0;
  for (int i = 0; i < kSteps; ++i) {
    d.step();
    drift = std::max(drift, std::abs(d.observe().sediment_volume / o0.sediment_volume - 1));
  }
  const auto o = d.observe();
  const auto all = d.gather();
  INFO("ranks " << world_size() << ", sediment volume drift " << drift);
  CHECK(drift <= kConservationTol);
  CHECK(std::abs(o.water_mass / o0.water_mass - 1) <= kConservationTol);
  CHECK(o.alpha_min >= 0.0);
  if (is_root()) {
    sand_sim ref(scene, p);
    for (int i = 0; i < kSteps; ++i) ref.step();
    CHECK(d.time() == ref.time());
    CHECK(ids_are_each_once(all, scene.size()));
    CHECK(first_difference(all, sorted_by_id(ref)) == "");
  }
}

TEST_CASE("a blow-up on one rank stops every rank with a diagnostic", "[mpi][guards]") {
  auto scene = small_dam_break();
  auto p = water_params(true);
  p.fixed_dt = 0.05;  // far beyond the CFL limit: the run must stop within a few steps
  water_dsim d(MPI_COMM_WORLD, scene, p);
  bool stopped = false;
  std::string what;
  for (int i = 0; i < 50 && !stopped; ++i) {
    try {
      d.step();
    } catch (const tps::blow_up_error& e) {
      stopped = true;
      what = e.what();
    }
  }
  INFO(what);
  CHECK(stopped);
  CHECK(what.find("run stopped at step") != std::string::npos);
}

}  // namespace test_decomposed_runs
