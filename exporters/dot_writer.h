// Writes a Graphviz drawing of a small MDP: decision points i across, last-localized waypoint j
// down (the triangle of the paper's Fig. 2b), absorbing states in a last column, edges labelled
// with action and k/N. Big models make unreadable drawings, so they are refused unless forced.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "abstraction/triangular_mdp.h"

namespace tradeoff::exporters {

inline constexpr std::size_t kDotMaxStates = 150;

struct DotOptions {
  bool force = false;                     // draw even above max_states
  std::size_t max_states = kDotMaxStates;
};

// Throws InputError (field "--format dot") when the MDP has more than max_states states and
// force is not set; `name` is the file name used in that message.
void write_dot(const TriangularMdp& mdp, std::ostream& out, const DotOptions& options = {},
               const std::string& name = "model.dot");
void write_dot(const TriangularMdp& mdp, const std::string& path, const DotOptions& options = {});

// The refusal check alone, so callers can skip the file instead of failing.
bool dot_too_large(const TriangularMdp& mdp, const DotOptions& options);

}  // namespace tradeoff::exporters
