// read_file_bytes: a whole file as a string of bytes, for the copies and small files the tool
// reads whole (a scenario copied into OUT, a sweep file, an external program's log).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace tradeoff {

// Empty when the file cannot be opened; callers that must tell check the path first.
inline std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace tradeoff
