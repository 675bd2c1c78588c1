/// \file distributed_checkpoint.hpp
/// \brief Checkpoints of a decomposed run, restartable on any number of ranks.
///
/// `save_distributed_checkpoint(dir, stem, sim, configuration)` (collective): every rank writes
/// its owned particles, bit for bit with the clock, to `<dir>/<stem>_rNNNN.h5` (the format of
/// io::save_checkpoint); after every rank has finished, rank 0 writes `<dir>/<stem>.ranks`, the
/// number of files. A set without that file, or with fewer files, is incomplete and refused.
///
/// `load_distributed_checkpoint<Sim>(comm, dir, stem, configuration)` (collective): rank r of
/// the P ranks of `comm` reads files r, r + P, r + 2P, … and returns their particles with the
/// clock, for the restart constructor of mpi::distributed_simulation, which balances the split
/// over all particles and moves them to their owners at the first exchange. With
/// `order_ties_by_id` the restarted run equals the uninterrupted one bit for bit, whatever the
/// rank counts before and after. Host only; needs HDF5.
#pragma once

#include "twophase_sph/io/simulation_io.hpp"
#include "twophase_sph/mpi/communicator.hpp"

#if __has_include(<hdf5.h>)

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace twophase_sph::mpi {

namespace detail {
inline std::filesystem::path rank_checkpoint(const std::filesystem::path& dir, const std::string& stem, int rank) {
  char r[16];
  std::snprintf(r, sizeof r, "%04d", rank);
  return dir / (stem + "_r" + r + ".h5");
}
}  // namespace detail

/// Writes the checkpoint of a distributed_simulation (see the file comment).
template <class DistributedSim>
void save_distributed_checkpoint(const std::filesystem::path& dir, const std::string& stem, const DistributedSim& sim,
                                 const std::string& configuration) {
  const communicator& comm = sim.comm();
  if (comm.is_root()) {
    std::filesystem::create_directories(dir);
    std::error_code ec;
    std::filesystem::remove(dir / (stem + ".ranks"), ec);  // the set is incomplete until rewritten
  }
  comm.barrier();
  io::save_checkpoint(detail::rank_checkpoint(dir, stem, comm.rank()), sim, configuration);
  comm.barrier();
  if (comm.is_root()) {
    const auto tmp = dir / (stem + ".ranks.tmp");
    {
      std::ofstream out(tmp, std::ios::trunc);
      out << comm.size() << "\n";
      out.close();
      if (!out) throw std::runtime_error("twophase_sph::mpi: cannot write '" + tmp.string() + "'");
    }
    std::filesystem::rename(tmp, dir / (stem + ".ranks"));
  }
  comm.barrier();
}

/// This rank's share of a distributed checkpoint (see the file comment).
template <class DistributedSim>
io::loaded_checkpoint<DistributedSim> load_distributed_checkpoint(const communicator& comm,
                                                                  const std::filesystem::path& dir,
                                                                  const std::string& stem,
                                                                  const std::string& configuration) {
  int files = 0;
  {
    std::ifstream in(dir / (stem + ".ranks"));
    if (!(in >> files) || files < 1)
      throw std::runtime_error("twophase_sph::mpi: '" + (dir / (stem + ".ranks")).string() +
                               "' is missing or unreadable: the checkpoint set is incomplete");
  }
  io::loaded_checkpoint<DistributedSim> out;
  bool first = true;
  for (int q = comm.rank(); q < files; q += comm.size()) {
    const auto part = io::load_checkpoint<DistributedSim>(detail::rank_checkpoint(dir, stem, q), configuration);
    if (first) {
      out.time = part.time, out.step = part.step, out.dt = part.dt;
      first = false;
    } else if (part.time != out.time || part.step != out.step) {
      throw std::runtime_error("twophase_sph::mpi: the files of checkpoint '" + stem + "' hold different times");
    }
    out.particles.append(part.particles);
  }
  // ranks without a file take the clock from rank 0's
  double clock[3] = {first ? -1e300 : out.time, first ? -1e300 : double(out.step), first ? -1e300 : out.dt};
  comm.max_all(clock, 3);
  out.time = clock[0], out.step = long(clock[1]), out.dt = clock[2];
  return out;
}

}  // namespace twophase_sph::mpi

#endif
