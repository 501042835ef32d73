// Policy: a randomized memoryless schedule of any MDP the solver accepts (triangular or general),
// stored as pi(choice k | state s) aligned with the MDP's own states and choices. The solver
// produces and evaluates these; Schedule (solver/schedule.h) is the (i, j)-keyed view of a
// Policy on a triangular MDP that the CLI, the files and the validation use.
#pragma once

#include <cstdint>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"

namespace tradeoff {

class Policy {
 public:
  Policy() = default;
  // Every probability zero; fill it with set().
  explicit Policy(const TriangularMdp& mdp);
  // The deterministic schedule taking choice `choice[s]` in state s.
  static Policy deterministic(const TriangularMdp& mdp, const std::vector<std::uint8_t>& choice);

  std::size_t state_count() const { return begin_.empty() ? 0 : begin_.size() - 1; }
  std::size_t choice_count(StateId s) const { return begin_[s + 1] - begin_[s]; }
  double probability(StateId s, std::size_t k) const { return p_[begin_[s] + k]; }
  void set(StateId s, std::size_t k, double p) { p_[begin_[s] + k] = p; }
  // True when one choice has probability 1 (up to 1e-12).
  bool is_deterministic(StateId s) const;

 private:
  std::vector<std::uint32_t> begin_;
  std::vector<double> p_;
};

// All five objectives of `policy` on `mdp`, by one forward pass from the initial state.
// Throws InputError if the MDP is not acyclic (see CompiledMdp).
ObjectiveValues evaluate_policy(const TriangularMdp& mdp, const Policy& policy);

}  // namespace tradeoff
