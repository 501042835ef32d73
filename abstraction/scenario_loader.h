// Loading scenario.yaml into a validated Scenario. Every problem is an InputError naming the
// file, the YAML line and the field, and what was expected; unknown keys (typos) are errors too.
#pragma once

#include <string>

#include "abstraction/scenario.h"

namespace tradeoff {

Scenario load_scenario(const std::string& path);
// For tests and fuzzing: parse YAML text; `source_name` is used in error messages.
Scenario load_scenario_text(const std::string& yaml_text, const std::string& source_name);

}  // namespace tradeoff
