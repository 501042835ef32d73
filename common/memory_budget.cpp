#include "common/memory_budget.h"

#include <algorithm>
#include <limits>

#include "common/input_error.h"

namespace tradeoff {

std::size_t total_bytes(const std::vector<MemoryPart>& parts) {
  std::size_t total = 0;
  for (const MemoryPart& p : parts)
    total = p.bytes > std::numeric_limits<std::size_t>::max() - total ? std::numeric_limits<std::size_t>::max()
                                                                       : total + p.bytes;
  return total;
}

void check_memory_budget(const std::vector<MemoryPart>& parts, std::size_t cap_bytes) {
  const std::size_t need = total_bytes(parts);
  if (need <= cap_bytes || parts.empty()) return;
  const auto largest = std::max_element(parts.begin(), parts.end(),
                                        [](const MemoryPart& a, const MemoryPart& b) { return a.bytes < b.bytes; });
  std::string breakdown;
  for (const MemoryPart& p : parts)
    breakdown += (breakdown.empty() ? "" : ", ") + std::to_string(p.bytes >> 20) + " MiB for " + p.what;
  throw InputError(largest->source, 0, largest->field,
                   "about " + std::to_string(need >> 20) + " MiB needed, above the memory cap of " +
                       std::to_string(cap_bytes >> 20) + " MiB, mostly for " + largest->what + " (" + breakdown +
                       "); expected " + largest->remedy + " or a larger --max-memory");
}

}  // namespace tradeoff
