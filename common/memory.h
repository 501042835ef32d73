// Physical memory of this machine, for the default memory caps (--max-memory).
#pragma once

#include <cstddef>

namespace tradeoff {

std::size_t physical_memory_bytes();

}  // namespace tradeoff
