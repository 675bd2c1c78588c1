/// \file particles_by_id.hpp
/// \brief Comparing two runs particle by particle: a field of every particle indexed by its id
///        (runs sort particles differently), and the largest difference between two such lists.
#pragma once

#include <twophase_sph/core/fields.hpp>
#include <twophase_sph/core/particle_set.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace tps_test {

/// Component `component` of field Tag of every particle of `s`, at index = particle id.
/// \tparam Set a twophase_sph::particle_set (any memory space: it is copied to the host) whose
/// fields include fields::id and Tag.
template <class Set, class Tag>
std::vector<double> field_by_id(const Set& s, Tag, int component = 0) {
  twophase_sph::particle_set<Set::dim, typename Set::real_type, typename Set::fields, twophase_sph::memory::host> h(s);
  std::vector<double> out(std::size_t(h.size()));
  for (int i = 0; i < h.size(); ++i)
    out[std::size_t(h.template component<twophase_sph::fields::id>()[i])] = double(
        h.template component<Tag>(component)[i]);
  return out;
}

/// max_i |a_i − b_i| over two lists of the same length.
inline double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double w = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) w = std::max(w, std::abs(a[i] - b[i]));
  return w;
}

}  // namespace tps_test
