/// \file device_binding.hpp
/// \brief One GPU per rank on a node: rank r of the ranks sharing a node uses device
///        r mod (devices on the node). Call it after MPI_Init and before making any simulation.
#pragma once

#include "twophase_sph/core/execution.hpp"
#include "twophase_sph/mpi/communicator.hpp"

#include <stdexcept>
#include <string>

namespace twophase_sph::mpi {

/// The rank of this process among the ranks of `comm` on the same node.
inline int node_local_rank(MPI_Comm comm) {
  MPI_Comm node;
  check_mpi(MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node), "MPI_Comm_split_type");
  int r = 0;
  MPI_Comm_rank(node, &r);
  MPI_Comm_free(&node);
  return r;
}

/// Selects this rank's GPU in CUDA builds and returns its index; returns -1 (and does nothing)
/// in host-only builds. Throws std::runtime_error when a CUDA build finds no GPU.
inline int bind_device_to_rank(MPI_Comm comm) {
  const int local = node_local_rank(comm);
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_CUDA
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess || count == 0)
    throw std::runtime_error("twophase_sph::mpi: this CUDA build found no GPU for rank " + std::to_string(local));
  const int device = local % count;
  if (cudaSetDevice(device) != cudaSuccess)
    throw std::runtime_error("twophase_sph::mpi: cudaSetDevice(" + std::to_string(device) + ") failed");
  return device;
#else
  (void)local;
  return -1;
#endif
}

}  // namespace twophase_sph::mpi
