// Paths of the real PRISM / PRISM-games outputs committed under test/data/prism/ (see its
// README for the program versions) and a helper to read them.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace tradeoff::test {

inline std::string prism_fixture(const std::string& name) {
  return std::string(TRADEOFF_SOURCE_DIR) + "/test/data/prism/prism-4.10.2-dev/" + name;
}
inline std::string games_fixture(const std::string& name) {
  return std::string(TRADEOFF_SOURCE_DIR) + "/test/data/prism/prism-games-3.2.5-dev/" + name;
}
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace tradeoff::test
