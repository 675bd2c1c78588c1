/// \file distributed_snapshots.hpp
/// \brief Snapshots of a decomposed run that ParaView opens as one data set: every rank writes
///        its own particles to `<dir>/<base>_r<rank, 4 digits>_<index>.h5` (the layout of
///        io/snapshot_writer.hpp, with that rank's own `<base>_r<rank>.xdmf`), and rank 0
///        writes `<dir>/<base>.xdmf`: a temporal collection whose every time is a spatial
///        collection of the ranks' grids. Host only; needs HDF5 (and MPI).
///
/// Open `<base>.xdmf` in ParaView (Xdmf3 reader) for the whole run. Every file is written to a
/// `.tmp` name and renamed, and `<base>.xdmf` is rewritten only after every rank's file of
/// that time is complete (an all-gather follows each rank's write), so a reader never sees a
/// partial data set. A series always starts afresh (truncate); ranks without particles at a
/// time still write their (empty) file, and the index leaves them out.
#pragma once

#include "twophase_sph/io/simulation_io.hpp"
#include "twophase_sph/mpi/communicator.hpp"

#if __has_include(<hdf5.h>)

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace twophase_sph::mpi {

/// A time series of snapshots of a distributed_simulation (collective: every rank of `comm`
/// makes it and calls write at the same steps).
class distributed_series {
 public:
  distributed_series(const communicator& comm, std::filesystem::path dir, std::string base)
      : comm_(comm),
        dir_(std::move(dir)),
        base_(std::move(base)),
        mine_(dir_, rank_base(base_, comm.rank()), io::snapshot_series::open_mode::truncate) {
    if (comm_.is_root()) {
      std::error_code ec;
      std::filesystem::remove(xdmf_path(), ec);
    }
    comm_.barrier();
  }

  /// Writes this rank's owned particles of `sim` (a distributed_simulation) and, on rank 0,
  /// rewrites `<base>.xdmf`; returns this rank's file.
  template <class DistributedSim>
  std::filesystem::path write(const DistributedSim& sim) {
    const std::filesystem::path file = io::write_snapshot(mine_, sim);
    const io::snapshot_entry& e = mine_.entries().back();
    const std::vector<long> counts = comm_.all_gather(long(e.count));
    const std::vector<long> index = comm_.all_gather(long(e.index));
    if (comm_.is_root()) {
      std::vector<io::snapshot_entry> parts;
      for (int q = 0; q < comm_.size(); ++q) {
        if (counts[std::size_t(q)] == 0) continue;
        io::snapshot_entry p = e;  // same fields and types on every rank
        p.count = std::uint64_t(counts[std::size_t(q)]);
        p.index = std::size_t(index[std::size_t(q)]);
        p.file = rank_file(q, p.index);
        for (auto& f : p.fields) f.second.shape[0] = p.count;
        parts.push_back(std::move(p));
      }
      times_.push_back({e.time, std::move(parts)});
      write_index();
    }
    comm_.barrier();  // no rank goes on before the index names its file
    return file;
  }

  /// String attributes written on the root of this rank's later snapshot files (see
  /// io::snapshot_series::set_run_attributes).
  void set_run_attributes(std::map<std::string, std::string> attributes) {
    mine_.set_run_attributes(std::move(attributes));
  }

  /// `<dir>/<base>.xdmf` (written by rank 0).
  std::filesystem::path xdmf_path() const { return dir_ / (base_ + ".xdmf"); }
  /// The name of rank q's snapshot `index`.
  std::string rank_file(int q, std::size_t index) const {
    std::string digits = std::to_string(index);
    return rank_base(base_, q) + "_" + std::string(digits.size() < 6 ? 6 - digits.size() : 0, '0') + digits + ".h5";
  }
  /// Snapshots written so far.
  std::size_t size() const { return mine_.entries().size(); }

 private:
  struct time_entry {
    double time;
    std::vector<io::snapshot_entry> parts;
  };
  static std::string rank_base(const std::string& base, int rank) {
    char r[16];
    std::snprintf(r, sizeof r, "%04d", rank);
    return base + "_r" + r;
  }

  void write_index() const {
    std::string x =
        "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n <Domain>\n"
        "  <Grid Name=\"" +
        base_ + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < times_.size(); ++k) {
      x += "  <Grid Name=\"" + base_ + "_" + std::to_string(k) +
           "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n   <Time Value=\"" +
           io::snapshot_series::format(times_[k].time) + "\"/>\n";
      for (const io::snapshot_entry& p : times_[k].parts) x += io::snapshot_series::grid_xml(p, false);
      x += "  </Grid>\n";
    }
    x += "  </Grid>\n </Domain>\n</Xdmf>\n";
    const std::filesystem::path tmp = dir_ / (base_ + ".xdmf.tmp");
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << x;
      out.close();
      if (!out) throw std::runtime_error("twophase_sph::mpi::distributed_series: cannot write '" + tmp.string() + "'");
    }
    std::filesystem::rename(tmp, xdmf_path());
  }

  communicator comm_;
  std::filesystem::path dir_;
  std::string base_;
  io::snapshot_series mine_;
  std::vector<time_entry> times_;
};

}  // namespace twophase_sph::mpi

#endif
