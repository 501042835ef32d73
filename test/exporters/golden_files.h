// Golden-file comparison for exporter tests: compare a generated file with
// test/exporters/golden/<dir>/<file>, or overwrite the golden copy when the environment variable
// TRADEOFF_REGEN_GOLDEN is set (scripts/regen-golden.sh does that; review the diff).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace tradeoff::test {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string golden_path(const std::string& dir, const std::string& file) {
  return std::string(TRADEOFF_SOURCE_DIR) + "/test/exporters/golden/" + dir + "/" + file;
}

inline void expect_golden(const std::string& dir, const std::string& file, const std::string& actual) {
  const std::string path = golden_path(dir, file);
  if (std::getenv("TRADEOFF_REGEN_GOLDEN")) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing: run scripts/regen-golden.sh";
  EXPECT_EQ(read_file(path), actual) << "differs from " << path
                                     << " (if the change is intended: scripts/regen-golden.sh, then review the diff)";
}

// A fresh empty directory under the system temporary directory.
inline std::string temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() /
                     ("tradeoff-exporters-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace tradeoff::test
