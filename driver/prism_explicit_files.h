// Readers for the two explicit files the driver gets back from PRISM: the adversary written by
// `-exportadv` (a randomized memoryless strategy when computed by `-lp`) and the states file of
// `-exportstates` (.sta), which says which variable values each of PRISM's state indices has.
// Indices are PRISM's own; map them through the states file, never by assuming an order.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tradeoff {

// One line "src dst p action" of an adversary file: p = (probability of choosing `action` in
// src) x (probability of the transition to dst), printed by PRISM with 6 significant digits.
// States the strategy never visits (zero weight) have no lines.
struct AdversaryTransition {
  std::uint64_t source = 0;
  std::uint64_t target = 0;
  double probability = 0.0;
  std::string action;  // empty if the file has no action column (value iteration export)
  int line = 0;
};

struct AdversaryFile {
  std::uint64_t state_count = 0;  // first line "n ?" (or "n m")
  std::vector<AdversaryTransition> transitions;
};

AdversaryFile parse_adversary(const std::string& text, const std::string& file);
AdversaryFile read_adversary(const std::string& path);

// The per-state action distribution of an adversary: for each source state, each action's
// total weight divided by the state's total weight (so 6-digit rounding cancels out). States
// with no lines are absent.
std::map<std::uint64_t, std::map<std::string, double>> action_distributions(
    const AdversaryFile& adversary, const std::string& file);

// A .sta file: "(v1,v2,...)" then "index:(value,value,...)". Values are kept as text
// (integers, true/false, doubles).
struct StatesFile {
  std::vector<std::string> variables;
  std::vector<std::vector<std::string>> values;  // values[index]; every index 0..n-1 present

  // Position of a variable, or nullopt.
  std::optional<std::size_t> variable(const std::string& name) const;
  // The integer value of `name` in state `index`; throws InputError if not an integer.
  long long integer(std::size_t index, const std::string& name, const std::string& file) const;
};

StatesFile parse_states(const std::string& text, const std::string& file);
StatesFile read_states(const std::string& path);

// PRISM's logs and its exports of our models are kilobytes to some megabytes (a 300-waypoint
// model's adversary is about 10 MB); a larger file is not one of them (a runaway log, a device
// or FIFO at the path) and reading it whole would hold it in memory more than once.
inline constexpr std::uintmax_t kMaxPrismOutputBytes = std::uintmax_t{256} << 20;

// Reads a whole file written by PRISM; ExternalError naming it if it cannot be read, is not a
// regular file or is larger than kMaxPrismOutputBytes (checked before reading).
std::string read_text_file(const std::string& path, const char* what);

}  // namespace tradeoff
