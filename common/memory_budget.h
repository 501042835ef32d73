// A memory estimate split by what drives it (particles, waypoints, runs, threads ...), and the
// refusal above the cap that blames the largest part, where it came from and how to shrink it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tradeoff {

struct MemoryPart {
  std::string what;    // "10 particles per belief x 2 threads"
  std::size_t bytes = 0;
  std::string source;  // where the driver was given: a file, or "command line"
  std::string field;   // its field or option: "trajectory.waypoints", "--particles"
  std::string remedy;  // "fewer waypoints"
};

// Sum of the parts, saturating at SIZE_MAX.
std::size_t total_bytes(const std::vector<MemoryPart>& parts);

// Throws InputError when the parts add up to more than `cap_bytes`. The error is reported at the
// largest part's source and field, and lists every part with its MiB, so that a size driven by
// the waypoints is not blamed on the particles.
void check_memory_budget(const std::vector<MemoryPart>& parts, std::size_t cap_bytes);

}  // namespace tradeoff
