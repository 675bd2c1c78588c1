/// \file checkpoint.hpp
/// \brief Exact binary checkpoints of a run in one HDF5 file (host only; needs HDF5, see
///        hdf5_file.hpp; without it this header declares nothing).
///
/// Layout: root attributes `format` ("twophase_sph checkpoint"), `format_version` (1), `time`,
/// `step`, `dt`, `configuration`; 1-D datasets `/f64/<name>`, `/f32/<name>`, `/u32/<name>`,
/// `/u8/<name>` holding the arrays bit for bit (NaN payloads and -0 included). The file is
/// written to `<path>.tmp`, closed and renamed over `path`, so an interrupted write leaves the
/// previous checkpoint intact.
#pragma once

#include "twophase_sph/io/hdf5_file.hpp"

#if __has_include(<hdf5.h>)
#include <cstdint>
#include <exception>
#include <filesystem>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace twophase_sph::io {

/// \brief Everything a checkpoint holds. `configuration` is free-form text (e.g. the
///        serialized options) that the caller compares to refuse a checkpoint of another setup.
///        Array names must be non-empty, not ".", and contain no '/'.
struct checkpoint_data {
  double time = 0;
  std::int64_t step = 0;
  double dt = 0;  ///< the last time step
  std::string configuration;
  std::map<std::string, std::vector<double>> f64;
  std::map<std::string, std::vector<float>> f32;
  std::map<std::string, std::vector<std::uint32_t>> u32;
  std::map<std::string, std::vector<std::uint8_t>> u8;
};

namespace detail {

inline constexpr const char* checkpoint_format = "twophase_sph checkpoint";
inline constexpr std::int64_t checkpoint_version = 1;

template <class T>
void write_checkpoint_group(hdf5_file& h5, const char* group, const std::map<std::string, std::vector<T>>& arrays) {
  for (const auto& [name, values] : arrays) {
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
      throw std::invalid_argument("twophase_sph::io::write_checkpoint: invalid array name '" + name + "'");
    h5.write(std::string(group) + "/" + name, std::span<const T>(values));
  }
}

template <class T>
void read_checkpoint_group(const hdf5_file& h5, const char* group, std::map<std::string, std::vector<T>>& arrays) {
  if (!h5.exists(group)) return;
  for (const std::string& name : h5.list_datasets(group)) {
    const std::string path = std::string(group) + "/" + name;
    if (h5.info(path).shape.size() != 1) throw std::runtime_error("dataset '" + path + "' is not one-dimensional");
    arrays.emplace(name, h5.read<T>(path));
  }
}

}  // namespace detail

/// \brief Writes `data` to `path` atomically (via `<path>.tmp` and a rename); throws
///        std::runtime_error naming the file on failure, std::invalid_argument for a bad name.
inline void write_checkpoint(const std::filesystem::path& path, const checkpoint_data& data) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  try {
    hdf5_file h5(tmp, hdf5_file::mode::truncate);
    h5.set_attribute("format", detail::checkpoint_format);
    h5.set_attribute("format_version", detail::checkpoint_version);
    h5.set_attribute("time", data.time);
    h5.set_attribute("step", data.step);
    h5.set_attribute("dt", data.dt);
    h5.set_attribute("configuration", data.configuration);
    detail::write_checkpoint_group(h5, "f64", data.f64);
    detail::write_checkpoint_group(h5, "f32", data.f32);
    detail::write_checkpoint_group(h5, "u32", data.u32);
    detail::write_checkpoint_group(h5, "u8", data.u8);
    h5.close();
    std::filesystem::rename(tmp, path);
  } catch (const std::invalid_argument&) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("twophase_sph::io::write_checkpoint: cannot write '" + path.string() + "': " + e.what());
  }
}

/// \brief Reads a checkpoint written by write_checkpoint. A missing, unreadable, corrupt or
///        foreign file throws std::runtime_error whose message names `path`.
[[nodiscard]] inline checkpoint_data read_checkpoint(const std::filesystem::path& path) {
  try {
    const hdf5_file h5(path, hdf5_file::mode::read_only);
    if (!h5.has_attribute("format") || h5.get_attribute_string("format") != detail::checkpoint_format)
      throw std::runtime_error("not a twophase_sph checkpoint (no 'format' attribute)");
    if (const std::int64_t v = h5.get_attribute_int64("format_version"); v != detail::checkpoint_version)
      throw std::runtime_error("unsupported checkpoint format_version " + std::to_string(v));
    checkpoint_data d;
    d.time = h5.get_attribute_double("time");
    d.step = h5.get_attribute_int64("step");
    d.dt = h5.get_attribute_double("dt");
    d.configuration = h5.get_attribute_string("configuration");
    detail::read_checkpoint_group(h5, "f64", d.f64);
    detail::read_checkpoint_group(h5, "f32", d.f32);
    detail::read_checkpoint_group(h5, "u32", d.u32);
    detail::read_checkpoint_group(h5, "u8", d.u8);
    return d;
  } catch (const std::exception& e) {
    const std::string what = e.what(), p = path.string();
    throw std::runtime_error(what.find("'" + p + "'") != std::string::npos
                                 ? "twophase_sph::io::read_checkpoint: " + what
                                 : "twophase_sph::io::read_checkpoint: '" + p + "': " + what);
  }
}

}  // namespace twophase_sph::io
#endif
