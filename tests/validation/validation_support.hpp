/// \file validation_support.hpp
/// \brief The validation tests' access to tests/data: the measured tables by file name. Reading,
///        interpolation and line fits are twophase_sph/reference/measured_data.hpp's.
#pragma once

#include <twophase_sph/reference/measured_data.hpp>

#include <string>
#include <vector>

namespace tps_test {

using twophase_sph::reference::fit_line;
using twophase_sph::reference::interpolate;

/// The tests/data folder: $TWOPHASE_SPH_TEST_DATA when set, else the source tree's.
inline std::string test_data_dir() { return twophase_sph::reference::data_folder(TWOPHASE_SPH_TEST_DATA_DIR); }

/// Rows of a CSV file under tests/data (comment lines start with '#'; the first other line is the header).
inline std::vector<std::vector<std::string>> read_data_csv(const std::string& name) {
  return twophase_sph::reference::read_csv_rows(test_data_dir() + "/" + name);
}

}  // namespace tps_test
