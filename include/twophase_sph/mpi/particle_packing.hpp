/// \file particle_packing.hpp
/// \brief Particles to bytes and back, in blocks (one block per destination rank), in the
///        particle set's own memory space: every component of every field, bit for bit.
///
/// Layout of a block of c particles: for each component of each field in field-list order,
/// c values of that component. A particle therefore costs Set::field_bytes_per_particle() bytes.
#pragma once

#include <thrust/copy.h>
#include <thrust/memory.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace twophase_sph::mpi {

/// Writes the particles of `set`, taken as consecutive blocks of `counts[k]` particles, into
/// `out` (a vector of char in the set's memory space, resized to fit).
/// \tparam Set a particle_set. \tparam Bytes Set::vector_type<char> (or any resizable char vector
///         in the same memory space).
template <class Set, class Bytes>
void pack_blocks(const Set& set, const std::vector<std::size_t>& counts, Bytes& out) {
  std::size_t total = 0;
  for (std::size_t c : counts) total += c;
  if (total != std::size_t(set.size()))
    throw std::logic_error("twophase_sph::mpi::pack_blocks: blocks hold " + std::to_string(total) + " particles, set " +
                           std::to_string(set.size()));
  out.resize(total * Set::field_bytes_per_particle());
  char* dst = thrust::raw_pointer_cast(out.data());
  std::size_t pos = 0, first = 0;
  for (std::size_t c : counts) {
    set.for_each_component([&](const auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      const char* src = reinterpret_cast<const char*>(thrust::raw_pointer_cast(v.data())) + first * sizeof(T);
      thrust::copy(Set::space::policy(), src, src + c * sizeof(T), dst + pos);
      pos += c * sizeof(T);
    });
    first += c;
  }
}

/// The particles of consecutive blocks of `block_bytes[k]` bytes in `in` (as pack_blocks wrote
/// them), as one set in the memory space of Set.
template <class Set, class Bytes>
Set unpack_blocks(const Bytes& in, const std::vector<std::size_t>& block_bytes) {
  constexpr std::size_t per = Set::field_bytes_per_particle();
  std::size_t total = 0;
  for (std::size_t b : block_bytes) {
    if (b % per != 0)
      throw std::runtime_error("twophase_sph::mpi::unpack_blocks: a block of " + std::to_string(b) +
                               " bytes is not a whole number of " + std::to_string(per) + "-byte particles");
    total += b / per;
  }
  Set out(static_cast<int>(total));
  const char* src = thrust::raw_pointer_cast(in.data());
  std::size_t pos = 0, first = 0;
  for (std::size_t b : block_bytes) {
    const std::size_t c = b / per;
    out.for_each_component([&](auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      char* dst = reinterpret_cast<char*>(thrust::raw_pointer_cast(v.data())) + first * sizeof(T);
      thrust::copy(Set::space::policy(), src + pos, src + pos + c * sizeof(T), dst);
      pos += c * sizeof(T);
    });
    first += c;
  }
  return out;
}

}  // namespace twophase_sph::mpi
