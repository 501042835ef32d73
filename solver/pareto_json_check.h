// The integers of a pareto.json that its readers (schedule, compare, sweep) rely on: the format
// version and the vertex numbering, range-checked at full width so that none is misread.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tradeoff {

// Throws InputError naming `path` and the field: `version` not 1 or 2, a vertex's `vertex` not
// its 1-based position, sigma_on's or sigma_off's `vertex` neither null nor a vertex number.
void check_pareto_json_numbering(const nlohmann::json& root, const std::string& path);

}  // namespace tradeoff
