// A memoryless, possibly randomized schedule as the model writers take it: a probability per
// state and choice, and the name the files list it under (sigma_on, matched, vertex 3, ...).
#pragma once

#include <string>
#include <vector>

namespace tradeoff::exporters {

struct FixedSchedule {
  std::string name;
  std::vector<std::vector<double>> probability;  // [state id][choice index], the MDP's own order
};

}  // namespace tradeoff::exporters
