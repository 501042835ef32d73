// Loading scenario.yaml into a validated Scenario. Every problem is an InputError naming the
// file, the YAML line and the field, and what was expected; unknown keys (typos) are errors too.
#pragma once

#include <string>

#include "abstraction/scenario.h"

namespace YAML {
class Node;
}

namespace tradeoff {

// Limits that keep the work bounded (docs/scenario-format.md states them): the file's size, and
// the vertices of one polygon and of all polygons (every collision test near a boundary is
// linear in the vertex count, the self-intersection check quadratic in a polygon's).
inline constexpr std::size_t kMaxScenarioBytes = 1 << 20;
inline constexpr std::size_t kMaxPolygonVertices = 1000;
// The most localization modules a scenario may list (each adds a copy of the triangle).
inline constexpr std::size_t kMaxModules = 8;
inline constexpr std::size_t kMaxWorkspaceVertices = 2000;

// Refuses a path that is not a regular file (a directory, /dev/zero, a pipe) or is larger than
// kMaxScenarioBytes before reading it.
Scenario load_scenario(const std::string& path);
// For tests and fuzzing: parse YAML text (at most kMaxScenarioBytes, like a file); `source_name`
// is used in error messages.
Scenario load_scenario_text(const std::string& yaml_text, const std::string& source_name);

// The checks of load_scenario_text on a YAML tree already parsed (a sweep checks thousands of
// designs built as trees); source_hash stays empty, as there is no text to fingerprint.
Scenario load_scenario_tree(const YAML::Node& root, const std::string& source_name);

// One sensor mapping ({sigma, rate_hz, measures}, docs/scenario-format.md) of a `model` robot;
// `path` is its YAML path in errors (sensors.odometry). The caller checks the rate against dt_s.
Sensor load_sensor(const YAML::Node& node, const std::string& path, RobotModel model, const std::string& source_name);

// The fingerprint Scenario::source_hash holds (16 hex digits of FNV-1a over the bytes), for
// keys derived from scenarios (a sweep's design keys).
std::string scenario_fingerprint(const std::string& bytes);

}  // namespace tradeoff
