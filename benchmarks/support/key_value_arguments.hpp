// key_value_arguments: the command line of a benchmark as "--key value" pairs, in order.
// `--help` (or `-h`) prints the usage text and exits with 0; a key without its value, or a word
// that is not a key, is an error naming it, so nothing the user typed is silently ignored.
#pragma once

#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace twophase_sph_bench {

inline std::vector<std::pair<std::string, std::string>> key_value_arguments(int argc, char** argv,
                                                                           const std::string& usage) {
  std::vector<std::pair<std::string, std::string>> kv;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") {
      std::cout << usage << "\n";
      std::exit(0);
    }
    if (k.rfind("--", 0) != 0) throw std::invalid_argument("'" + k + "' is not an option (options start with --; see --help)");
    if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value (see --help)");
    kv.emplace_back(k, argv[++i]);
  }
  return kv;
}

}  // namespace twophase_sph_bench
