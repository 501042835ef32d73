// Parsers for the answers PRISM and PRISM-games print: a numerical `Result:` value (NaN means
// the constraints are infeasible), PRISM's two-objective Pareto list `[(a, b), ...]` (also the
// content of an -exportpareto file), and PRISM-games' "Resulting Pareto set:" block of vertices
// and `r:[...]` rays. Malformed text throws InputError naming the file and line.
#pragma once

#include <string>
#include <vector>

#include "driver/prism_log.h"

namespace tradeoff {

// A numerical result: a number (NaN, +/-Infinity allowed) or a Boolean.
struct PrismValue {
  enum class Kind { number, boolean } kind = Kind::number;
  double number = 0.0;  // for booleans 1 or 0
  bool infeasible() const;  // NaN: PRISM's answer when the constraints cannot be met
};

// Parses the text after "Result:" (e.g. "3.5077255871446225", "NaN", "true",
// "0.5 (value in the initial state)"). `file`/`line` name where it came from for errors.
PrismValue parse_result_value(const std::string& text, const std::string& file, int line);

// The single numerical result of a log; throws InputError if the log has none or several.
PrismValue single_result(const PrismLog& log, const std::string& log_path);

// PRISM's Pareto curve "[(1.9000000000000001, 0.855), (2.35, 0.891)]": points in the property's
// objective order, in PRISM's (unsorted) order.
std::vector<std::vector<double>> parse_pareto_list(const std::string& text,
                                                   const std::string& file, int line);

// PRISM-games' Pareto set: vertices and rays (directions of unboundedness), each with one value
// per objective in the property's order, 4 decimals as printed, in the printed order.
struct GamesParetoSet {
  std::vector<std::vector<double>> vertices;
  std::vector<std::vector<double>> rays;
};

// Reads the block after "Resulting Pareto set:" in a PRISM-games log (the bracketed list may
// span lines). Throws InputError if the block is missing or malformed.
GamesParetoSet parse_games_pareto_set(const std::string& log_text, const std::string& file);

}  // namespace tradeoff
