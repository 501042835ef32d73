// Reads an MDP in PRISM's explicit format (.tra with action labels, .lab, .trew; .sta is not
// needed) into a general TriangularMdp, so that `tradeoff pareto` can solve models exported by
// PRISM or by us. Labels "coll", "targ", "free" mark the absorbing states and "init" the initial
// one; .trew files named "energy", "energy_loc", "duration" give the rewards, others are ignored.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff::exporters {

// What the reader found besides the MDP (for messages and for mapping actions back).
struct ExplicitReadInfo {
  std::string tra_path, lab_path;
  std::vector<std::string> trew_paths;
  std::vector<std::string> rewards_read;     // reward structures used (energy, ...)
  std::vector<std::string> rewards_ignored;  // others, e.g. "time", "targ_r", or unnamed files
  // The action label of every choice as written in the .tra ([state][choice]). Labels that are
  // not tradeoff actions (on, off, sbo, end, stay, and on_NAME / sbo_NAME of a model with several
  // localization modules, read as on / sbo) become Action::stay on a probability-1 self-loop and
  // Action::end otherwise; the original names are kept here (the model read is a general MDP,
  // whose actions carry no module).
  std::vector<std::vector<std::string>> action_names;
};

// `path` is the .tra file, the common prefix ("OUT/model"), or a directory holding model.tra.
// Reward files: <prefix>.trew, <prefix><digits>.trew (PRISM's own export) and
// <prefix>-<name>.trew (ours), each named by its first comment line `# Reward structure "x"`.
// Throws InputError with file:line for: rows of a choice not summing to 1 (within 1e-9), unknown
// states, unsorted or malformed rows, counts not matching the header, cycles other than
// probability-1 self-loops, missing or ambiguous labels, and (path overload) no .trew at all.
TriangularMdp read_explicit_model(const std::string& path, ExplicitReadInfo* info = nullptr,
                                  std::size_t max_memory_bytes = 0);

// The same from streams (tests, fuzzing); names are used in messages.
struct ExplicitSources {
  std::istream* tra = nullptr;
  std::string tra_name;
  std::istream* lab = nullptr;
  std::string lab_name;
  std::vector<std::pair<std::istream*, std::string>> trew;  // (stream, name for messages)
  // The reader streams line by line; what it keeps grows with the rows. It counts the bytes of
  // every state, choice and transition as it adds them (twice, for the vectors' growth) and
  // refuses (InputError at the line reached) a model that would need more than this; 0 = no cap.
  std::size_t max_memory_bytes = 0;
};
TriangularMdp read_explicit_model(const ExplicitSources& sources, ExplicitReadInfo* info = nullptr);

}  // namespace tradeoff::exporters
