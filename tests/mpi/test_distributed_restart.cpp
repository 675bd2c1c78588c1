// Checkpoints of decomposed runs (run under mpiexec with 1-4 ranks): a run saved after 60 steps
// and restarted, on the same ranks or on rank 0 alone, equals the uninterrupted run bit for bit
// after 40 more steps (order_ties_by_id: the state alone fixes every sum's order). An
// incomplete checkpoint set is refused with a message naming the missing index.
#include "catch_compat.hpp"

#include <twophase_sph/mpi/distributed_checkpoint.hpp>
#include <twophase_sph/mpi/distributed_simulation.hpp>
#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>

#include <mpi.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace test_distributed_restart {  // a test group compiles its sources as one unit

#if __has_include(<hdf5.h>)

namespace tps = twophase_sph;

namespace {
using water = tps::single_phase<tps::density_filter<tps::filters::shepard>>;
using dsim_t = tps::mpi::distributed_simulation<2, double, water, tps::memory::device>;
const std::string kConfiguration = "mpi restart test/2D/double";

tps::scenes::scene<2, double> small_dam_break() {
  tps::scenes::tank_geometry<double> geo;
  geo.dx = 0.146 / 12;
  return tps::scenes::water_column_in_tank<2, double>(geo);
}
dsim_t::parameters params() {
  dsim_t::parameters p;
  p.eos.c0 = 10 * std::sqrt(2 * 9.81 * 0.292);
  p.filter_period = 7;
  p.order_ties_by_id = true;
  return p;
}
/// True when every component of every field holds the same bytes.
template <class Set>
bool same_bytes(const Set& a, const Set& b) {
  if (a.size() != b.size()) return false;
  std::vector<std::pair<const char*, std::size_t>> ca, cb;
  a.for_each_component([&](const auto& v) {
    ca.emplace_back(reinterpret_cast<const char*>(thrust::raw_pointer_cast(v.data())), v.size() * sizeof(v[0]));
  });
  b.for_each_component([&](const auto& v) {
    cb.emplace_back(reinterpret_cast<const char*>(thrust::raw_pointer_cast(v.data())), v.size() * sizeof(v[0]));
  });
  for (std::size_t c = 0; c < ca.size(); ++c)
    if (ca[c].second != cb[c].second || std::memcmp(ca[c].first, cb[c].first, ca[c].second) != 0) return false;
  return true;
}
}  // namespace

TEST_CASE("a restarted decomposed run equals the uninterrupted one, on any number of ranks", "[mpi][restart]") {
  const auto scene = small_dam_break();
  const auto p = params();
  const tps::mpi::communicator world(MPI_COMM_WORLD);
  const auto dir = std::filesystem::path("mpi_restart_test_np" + std::to_string(world.size()));

  dsim_t whole(MPI_COMM_WORLD, scene, p);
  for (int i = 0; i < 100; ++i) whole.step();
  const auto want = whole.gather();

  dsim_t first(MPI_COMM_WORLD, scene, p);
  for (int i = 0; i < 60; ++i) first.step();
  tps::mpi::save_distributed_checkpoint(dir, "state", first, kConfiguration);

  // the same ranks
  {
    const auto ck = tps::mpi::load_distributed_checkpoint<dsim_t>(world, dir, "state", kConfiguration);
    dsim_t again(MPI_COMM_WORLD, ck.particles, scene, p, ck.time, ck.step, ck.dt);
    CHECK(again.step_count() == 60);
    for (int i = 0; i < 40; ++i) again.step();
    const auto got = again.gather();
    if (world.is_root()) CHECK(same_bytes(got, want));
  }
  // rank 0 alone reads every file
  MPI_Comm alone;
  MPI_Comm_split(MPI_COMM_WORLD, world.is_root() ? 0 : MPI_UNDEFINED, 0, &alone);
  if (alone != MPI_COMM_NULL) {
    const tps::mpi::communicator one(alone);
    const auto ck = tps::mpi::load_distributed_checkpoint<dsim_t>(one, dir, "state", kConfiguration);
    CHECK(ck.particles.size() == scene.size());
    dsim_t again(alone, ck.particles, scene, p, ck.time, ck.step, ck.dt);
    for (int i = 0; i < 40; ++i) again.step();
    CHECK(same_bytes(again.gather(), want));
    MPI_Comm_free(&alone);
  }
  world.barrier();
}

TEST_CASE("an incomplete checkpoint set is refused", "[mpi][restart]") {
  const tps::mpi::communicator world(MPI_COMM_WORLD);
  const auto dir = std::filesystem::path("mpi_restart_missing_np" + std::to_string(world.size()));
  if (world.is_root()) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  world.barrier();
  std::string what;
  try {
    (void)tps::mpi::load_distributed_checkpoint<dsim_t>(world, dir, "state", kConfiguration);
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  CHECK(what.find("checkpoint set is incomplete") != std::string::npos);
}

#endif

}  // namespace test_distributed_restart
