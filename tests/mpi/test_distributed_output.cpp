// Snapshots of a decomposed run: every rank's file holds exactly its owned particles, the files
// of one time hold every particle once, and rank 0's <base>.xdmf lists, per time, one grid per
// rank with particles (a spatial collection), pointing at files that exist with that count.
#include "catch_compat.hpp"

#include <twophase_sph/mpi/distributed_simulation.hpp>
#include <twophase_sph/mpi/distributed_snapshots.hpp>
#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>

#include <mpi.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace test_distributed_output {  // a test group compiles its sources as one unit

#if __has_include(<hdf5.h>)

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
using water = tps::single_phase<>;
using dsim_t = tps::mpi::distributed_simulation<2, double, water, tps::memory::device>;

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("a decomposed run writes one XDMF over per-rank HDF5 files", "[mpi][io]") {
  tps::scenes::tank_geometry<double> geo;
  geo.dx = 0.146 / 10;
  const auto scene = tps::scenes::water_column_in_tank<2, double>(geo);
  dsim_t::parameters p;
  p.eos.c0 = 10 * std::sqrt(2 * 9.81 * 0.292);
  dsim_t sim(MPI_COMM_WORLD, scene, p);
  const tps::mpi::communicator comm(MPI_COMM_WORLD);
  const auto dir = std::filesystem::path("mpi_output_test_np" + std::to_string(comm.size()));
  tps::mpi::distributed_series series(comm, dir, "dam");
  series.write(sim);
  for (int i = 0; i < 40; ++i) sim.step();
  const auto mine = series.write(sim);

  // this rank's file holds its owned particles
  const tps::io::hdf5_file h5(mine, tps::io::hdf5_file::mode::read_only);
  const auto ids = h5.read<std::uint32_t>("id");
  CHECK(long(ids.size()) == sim.owned_count());

  // all files of the last time together hold every particle once
  std::vector<long> counts = comm.all_gather(long(ids.size()));
  long total = 0;
  for (long c : counts) total += c;
  CHECK(total == scene.size());
  if (comm.is_root()) {
    std::vector<std::uint32_t> all;
    for (int q = 0; q < comm.size(); ++q) {
      const tps::io::hdf5_file r(dir / series.rank_file(q, 1), tps::io::hdf5_file::mode::read_only);
      const auto v = r.read<std::uint32_t>("id");
      all.insert(all.end(), v.begin(), v.end());
    }
    std::sort(all.begin(), all.end());
    bool each_once = int(all.size()) == scene.size();
    for (std::size_t i = 0; each_once && i < all.size(); ++i) each_once = all[i] == std::uint32_t(i);
    CHECK(each_once);

    std::ofstream(dir / "expected_particles.txt") << scene.size() << "\n";  // for the ParaView check
    std::ifstream in(series.xdmf_path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string x = text.str();
    long with_particles = 0;
    for (long c : counts) with_particles += c > 0;
    CHECK(count_of(x, "CollectionType=\"Spatial\"") == 2);  // two times
    CHECK(count_of(x, "<Time Value=") == 2);
    CHECK(long(count_of(x, "GridType=\"Uniform\"")) >= with_particles + 1);  // both times, one per rank
    for (int q = 0; q < comm.size(); ++q)
      if (counts[std::size_t(q)] > 0) CHECK(x.find(series.rank_file(q, 1) + ":/position") != std::string::npos);
  }
}

#endif

}  // namespace test_distributed_output
