/// \file validation_support.hpp
/// \brief Small helpers of the validation tests: reading tests/data CSV files, interpolation,
///        least-squares lines.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tps_test {

/// The tests/data folder: $TWOPHASE_SPH_TEST_DATA when set (a test binary run away from the
/// source tree, e.g. prebuilt for the GPU machine), else the source tree's.
inline std::string test_data_dir() {
  const char* env = std::getenv("TWOPHASE_SPH_TEST_DATA");
  return (env && *env) ? std::string(env) : std::string(TWOPHASE_SPH_TEST_DATA_DIR);
}

/// Rows of a CSV file under tests/data (comment lines start with '#'; the first other line is the header).
inline std::vector<std::vector<std::string>> read_data_csv(const std::string& name) {
  const std::string path = test_data_dir() + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read test data " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

/// Linear interpolation of y(x) on increasing x; returns false outside the range.
inline bool interpolate(const std::vector<double>& x, const std::vector<double>& y, double at, double& out) {
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    if (x[i] <= at && at <= x[i + 1]) {
      out = x[i + 1] > x[i] ? y[i] + (y[i + 1] - y[i]) * (at - x[i]) / (x[i + 1] - x[i]) : y[i];
      return true;
    }
  return false;
}

/// Least-squares line y = slope x + intercept through the points with lo <= x <= hi.
inline std::pair<double, double> fit_line(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= lo && x[i] <= hi) n += 1, sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  if (n < 2) throw std::runtime_error("fit_line: fewer than two points in the window");
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {slope, (sy - slope * sx) / n};
}

}  // namespace tps_test
