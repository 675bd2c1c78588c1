/// \file communicator.hpp
/// \brief The few MPI collectives a decomposed run needs, on a communicator the caller owns
///        (no global state: the library never calls MPI_Init and never uses MPI_COMM_WORLD
///        itself). Every MPI error becomes a std::runtime_error naming the call.
#pragma once

#include <mpi.h>

#include <thrust/memory.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#if __has_include(<mpi-ext.h>)
#include <mpi-ext.h>  // Open MPI: MPIX_CUDA_AWARE_SUPPORT, MPIX_Query_cuda_support
#endif

namespace twophase_sph::mpi {

/// Throws std::runtime_error when an MPI call did not return MPI_SUCCESS.
inline void check_mpi(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(code, text, &len);
  throw std::runtime_error(std::string("twophase_sph::mpi: ") + call +
                           " failed: " + std::string(text, std::size_t(len)));
}

/// True when the MPI library can read and write CUDA device memory (Open MPI built with CUDA
/// support, asked at run time); false for any other MPI or when the answer is not known.
inline bool mpi_is_cuda_aware() {
#if defined(MPIX_CUDA_AWARE_SUPPORT) && MPIX_CUDA_AWARE_SUPPORT
  return MPIX_Query_cuda_support() == 1;
#else
  return false;
#endif
}

/// A personalised all-to-all in flight (communicator::start_all_to_all). The send and receive
/// buffers, and this object, must stay in place until communicator::wait has returned.
struct pending_all_to_all {
  MPI_Request request = MPI_REQUEST_NULL;
  bool started = false;               ///< true from start_all_to_all until wait
  std::vector<int> sc, sd, rc, rd;    ///< byte counts and displacements (MPI reads them until done)
  std::vector<std::size_t> received;  ///< bytes received from each rank
};

/// A non-owning handle on an MPI communicator with the collectives of a decomposed run.
class communicator {
 public:
  /// \param comm an MPI communicator (MPI must be initialised, and stay so while this is used)
  explicit communicator(MPI_Comm comm) : comm_(comm) {
    int init = 0;
    MPI_Initialized(&init);
    if (!init) throw std::logic_error("twophase_sph::mpi: MPI_Init must be called before a communicator is made");
    check_mpi(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
    check_mpi(MPI_Comm_size(comm_, &size_), "MPI_Comm_size");
  }

  MPI_Comm get() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  void max_all(double* v, int n) const {
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce(max)");
  }
  void min_all(double* v, int n) const {
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MIN, comm_), "MPI_Allreduce(min)");
  }
  void sum_all(double* v, int n) const {
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, comm_), "MPI_Allreduce(sum)");
  }
  void sum_all(long* v, int n) const {
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_LONG, MPI_SUM, comm_), "MPI_Allreduce(sum)");
  }
  bool any_all(bool local) const {
    int v = local ? 1 : 0;
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LOR, comm_), "MPI_Allreduce(lor)");
    return v != 0;
  }
  void barrier() const { check_mpi(MPI_Barrier(comm_), "MPI_Barrier"); }

  /// Every rank's `value`, on every rank (index = rank).
  std::vector<long> all_gather(long value) const {
    std::vector<long> out(static_cast<std::size_t>(size_));
    check_mpi(MPI_Allgather(&value, 1, MPI_LONG, out.data(), 1, MPI_LONG, comm_), "MPI_Allgather");
    return out;
  }

  /// Personalised all-to-all of byte blocks: `send` holds the block for rank q at
  /// [send_displs[q], send_displs[q] + send_bytes[q]); returns the byte counts received from each
  /// rank and fills `recv` (resized with `resize(total)`, data() passed to MPI). The buffers may be
  /// device memory when the MPI is CUDA-aware.
  template <class RecvBuffer>
  std::vector<std::size_t> all_to_all(const char* send, const std::vector<std::size_t>& send_bytes,
                                      RecvBuffer& recv) const {
    pending_all_to_all op;
    exchange_counts(send_bytes, recv, op);
    check_mpi(MPI_Alltoallv(send, op.sc.data(), op.sd.data(), MPI_BYTE, raw(recv), op.rc.data(), op.rd.data(), MPI_BYTE,
                            comm_),
              "MPI_Alltoallv");
    return op.received;
  }

  /// The same exchange, started (the byte counts travel at once, the data with MPI_Ialltoallv):
  /// `recv` is resized now and filled by the time wait(op) returns.
  template <class RecvBuffer>
  void start_all_to_all(const char* send, const std::vector<std::size_t>& send_bytes, RecvBuffer& recv,
                        pending_all_to_all& op) const {
    if (op.started) throw std::logic_error("twophase_sph::mpi: start_all_to_all on an exchange still in flight");
    exchange_counts(send_bytes, recv, op);
    check_mpi(MPI_Ialltoallv(send, op.sc.data(), op.sd.data(), MPI_BYTE, raw(recv), op.rc.data(), op.rd.data(),
                             MPI_BYTE, comm_, &op.request),
              "MPI_Ialltoallv");
    op.started = true;
  }
  /// Lets a started exchange advance (MPI_Test); true when it has completed.
  bool test(pending_all_to_all& op) const {
    if (op.request == MPI_REQUEST_NULL) return true;
    int done = 0;
    check_mpi(MPI_Test(&op.request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    return done != 0;
  }
  /// Waits for a started exchange; returns the bytes received from each rank.
  const std::vector<std::size_t>& wait(pending_all_to_all& op) const {
    if (!op.started) throw std::logic_error("twophase_sph::mpi: wait on an exchange that was not started");
    check_mpi(MPI_Wait(&op.request, MPI_STATUS_IGNORE), "MPI_Wait");
    op.started = false;
    return op.received;
  }

  /// Gathers byte blocks on rank 0 (returns each rank's byte count there; empty elsewhere).
  std::vector<std::size_t> gather(const char* send, std::size_t bytes, std::vector<char>& recv) const {
    const int n = to_int(bytes);
    std::vector<int> counts(static_cast<std::size_t>(size_)), displs(static_cast<std::size_t>(size_));
    check_mpi(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_), "MPI_Gather");
    std::vector<std::size_t> out;
    if (is_root()) {
      std::size_t total = 0;
      for (int q = 0; q < size_; ++q) {
        displs[std::size_t(q)] = to_int(total);
        total += std::size_t(counts[std::size_t(q)]);
        out.push_back(std::size_t(counts[std::size_t(q)]));
      }
      recv.resize(total);
    }
    check_mpi(MPI_Gatherv(send, n, MPI_BYTE, is_root() ? recv.data() : nullptr, counts.data(), displs.data(), MPI_BYTE,
                          0, comm_),
              "MPI_Gatherv");
    return out;
  }

 private:
  /// Byte counts and displacements of both sides (MPI_Alltoall of the counts); resizes `recv`.
  template <class RecvBuffer>
  void exchange_counts(const std::vector<std::size_t>& send_bytes, RecvBuffer& recv, pending_all_to_all& op) const {
    const auto n = static_cast<std::size_t>(size_);
    op.sc.assign(n, 0);
    op.sd.assign(n, 0);
    op.rc.assign(n, 0);
    op.rd.assign(n, 0);
    op.received.assign(n, 0);
    std::size_t offset = 0;
    for (std::size_t q = 0; q < n; ++q) {
      op.sc[q] = to_int(send_bytes[q]);
      op.sd[q] = to_int(offset);
      offset += send_bytes[q];
    }
    check_mpi(MPI_Alltoall(op.sc.data(), 1, MPI_INT, op.rc.data(), 1, MPI_INT, comm_), "MPI_Alltoall");
    std::size_t total = 0;
    for (std::size_t q = 0; q < n; ++q) {
      op.rd[q] = to_int(total);
      op.received[q] = std::size_t(op.rc[q]);
      total += op.received[q];
    }
    to_int(total);
    recv.resize(total);
  }

  static int to_int(std::size_t n) {
    if (n > std::size_t(std::numeric_limits<int>::max()))
      throw std::runtime_error("twophase_sph::mpi: a message of " + std::to_string(n) +
                               " bytes exceeds MPI's int count (2^31 - 1); use more ranks");
    return int(n);
  }
  template <class B>
  static char* raw(B& b) {
    return reinterpret_cast<char*>(thrust::raw_pointer_cast(b.data()));
  }

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
};

}  // namespace twophase_sph::mpi
