/// \file measured_data.hpp
/// \brief Reading measured data sets (CSV tables such as tests/data/*.csv) and comparing with them:
///        linear interpolation and least-squares lines.
///
/// Table format: lines starting with '#' are comments (sources, units, how the data were taken),
/// the first other line is the header (column names), every further non-empty line one row of
/// comma-separated cells.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace twophase_sph::reference {

/// The rows of a CSV table (comment lines and the header line left out), each as its cells.
/// Throws std::runtime_error naming the path when the file cannot be read.
inline std::vector<std::vector<std::string>> read_csv_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read data table " + path);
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

/// The folder of the measured data sets: $TWOPHASE_SPH_TEST_DATA when set (a binary run away from
/// the source tree, e.g. prebuilt for another machine), else `built_in` (the build's tests/data).
inline std::string data_folder(const std::string& built_in) {
  const char* env = std::getenv("TWOPHASE_SPH_TEST_DATA");
  return (env && *env) ? std::string(env) : built_in;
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
/// Throws std::runtime_error when fewer than two points lie in the window.
inline std::pair<double, double> fit_line(const std::vector<double>& x, const std::vector<double>& y, double lo,
                                          double hi) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= lo && x[i] <= hi) n += 1, sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  if (n < 2) throw std::runtime_error("fit_line: fewer than two points in the window");
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {slope, (sy - slope * sx) / n};
}

}  // namespace twophase_sph::reference
