// Command lines of the examples and benchmarks (CLI11) and their JSON outputs (nlohmann-json):
// typed options with range checks, a generated --help, `--config FILE` (TOML/INI) to keep a
// scene's parameters in a file, exit code 2 on bad input, the effective configuration written
// next to the results, and summaries that never hold a non-finite number. Not part of the library.
#pragma once

#include <twophase_sph/config.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace examples {

/// Exit code of every refused command line (and of any error before the work starts).
inline constexpr int bad_input_exit_code = 2;

/// Refuses "inf", "nan" and anything that is not a number (CLI::Range lets NaN through).
inline const CLI::Validator finite_number(
    [](std::string& text) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
      if (!std::isfinite(v)) return "must be a finite number, got " + text;
      return {};
    },
    "", "FINITE");

/// A real option `name` (e.g. "--dx") in [lo, hi]: finite, range-checked, default shown in --help.
inline CLI::Option* add_real(CLI::App& app, const std::string& name, double& value, double lo, double hi,
                             const std::string& help) {
  return app.add_option(name, value, help)->check(finite_number)->check(CLI::Range(lo, hi));
}
/// The same for a float variable (a scene's geometry in float).
inline CLI::Option* add_real(CLI::App& app, const std::string& name, float& value, double lo, double hi,
                             const std::string& help) {
  return app.add_option(name, value, help)->check(finite_number)->check(CLI::Range(lo, hi));
}

/// An application with the conventions of the examples: defaults shown in --help, `--config FILE`.
inline void set_conventions(CLI::App& app) {
  app.option_defaults()->always_capture_default();
  app.set_config("--config", "", "read options from this TOML/INI file (key = value, keys as the long option names)")
      ->type_name("FILE");
}

/// Parses the command line. Returns the exit code when the program must stop now: 0 after
/// --help, 2 (bad_input_exit_code) after any refused input, with CLI11's message naming the option.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints the help, or the error and a hint
    return rc == 0 ? 0 : bad_input_exit_code;
  }
  return std::nullopt;
}

/// Writes the effective configuration (every option, defaults included, with descriptions) to
/// `<dir>/config.toml`, which `--config` reads back; returns the path.
inline std::filesystem::path write_configuration(const CLI::App& app, const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "config.toml";
  std::ofstream out(file);
  out << app.config_to_str(true, true);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file;
}

/// The effective options as strings (option name without dashes → value), for run attributes.
inline std::map<std::string, std::string> option_values(const CLI::App& app) {
  std::map<std::string, std::string> out;
  for (const CLI::Option* o : app.get_options()) {
    const std::string name = o->get_single_name();
    if (name.empty() || name == "help" || name == "config") continue;
    const auto& given = o->results();
    if (given.empty()) {
      out[name] = o->get_default_str();
    } else {
      std::string v;
      for (std::size_t i = 0; i < given.size(); ++i) v += (i ? "," : "") + given[i];
      out[name] = v;
    }
  }
  return out;
}

#if !defined(TWOPHASE_SPH_GIT_COMMIT)
#define TWOPHASE_SPH_GIT_COMMIT "unknown"  // set by examples/CMakeLists.txt from `git rev-parse`
#endif

/// What a run's outputs record of how it was made: every option's effective value, the physics
/// chosen, the library version and the source commit (snapshot root attributes, summary.json).
inline std::map<std::string, std::string> run_attributes(const CLI::App& app, const std::string& program,
                                                         const std::string& physics) {
  std::map<std::string, std::string> out;
  for (const auto& [key, value] : option_values(app)) out["option." + key] = value;
  out["program"] = program;
  out["physics"] = physics;
  out["twophase_sph_version"] = TWOPHASE_SPH_VERSION_STRING;
  out["git_commit"] = TWOPHASE_SPH_GIT_COMMIT;
  return out;
}

/// Sets `j[key]` to `value` if finite, else to null with the reason in `j["null_reasons"][key]`
/// (JSON has no inf or NaN).
inline void put_number(nlohmann::ordered_json& j, const std::string& key, double value,
                       const std::string& why_not_finite) {
  if (std::isfinite(value)) {
    j[key] = value;
  } else {
    j[key] = nullptr;
    j["null_reasons"][key] = why_not_finite + " (value " + std::to_string(value) + ")";
  }
}

/// Writes `j` (indented) to `file`; throws if the file cannot be written.
inline void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& j) {
  std::ofstream out(file);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

/// Whether an example's run left particle snapshots to draw frames from.
enum class frames { written, need_hdf5, none };

/// The line every example ends with: how to draw its pictures. `arguments` are added to the
/// command (e.g. "--field velocity"); frames need the HDF5 series.
inline void print_plot_hint(const std::filesystem::path& dir, frames state, const std::string& arguments = {}) {
  const std::string command = "PYTHONPATH=python /usr/bin/python3 -m twophase_sph_plot demo " + dir.string() +
                              (arguments.empty() ? "" : " " + arguments);
  if (state == frames::need_hdf5)
    std::cout << "pictures: the frames need the HDF5 snapshots (a build with HDF5); the curves: " << command << "\n";
  else std::cout << "pictures: " << command << "\n";
}

#if defined(TWOPHASE_SPH_HAVE_HDF5)
inline constexpr frames frames_of_this_build = frames::written;
#else
inline constexpr frames frames_of_this_build = frames::need_hdf5;
#endif

}  // namespace examples
