/// \file errors.hpp
/// \brief The error types of twophase_sph (bad input before a run starts is std::invalid_argument).
#pragma once

#include <stdexcept>

namespace twophase_sph {

/// Thrown when a run cannot go on; what() names the step, time, particle id and field.
class blow_up_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace twophase_sph
