// CompiledMdp: the solver's flat, cache-friendly copy of a TriangularMdp (or a general acyclic
// MDP) with its states renumbered in topological order, so that every backward (weighted sum)
// and forward (evaluation) pass is one sweep over contiguous arrays. Internal to the solver;
// other code passes TriangularMdp and gets results keyed by the MDP's own state ids.
#pragma once

#include <cstdint>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff {

class CompiledMdp {
 public:
  // Throws InputError (source "MDP") if the MDP has a cycle other than the self-loop of an
  // absorbing state, a partial self-loop, an absorbing self-loop with a non-zero reward, a
  // state without choices, or a distribution that does not sum to 1.
  explicit CompiledMdp(const TriangularMdp& mdp);

  std::uint32_t state_count() const { return static_cast<std::uint32_t>(state_of_.size()); }
  std::uint32_t choice_count() const { return static_cast<std::uint32_t>(choice_state_.size()); }
  // Positions are topological: every transition goes from a position to a larger one.
  std::uint32_t initial() const { return initial_; }
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::uint32_t coll() const { return coll_; }  // kNone if the MDP has no coll state
  std::uint32_t targ() const { return targ_; }

  // Choices of position p are [choice_begin(p), choice_begin(p+1)), in the MDP's order.
  std::uint32_t choice_begin(std::uint32_t p) const { return choice_begin_[p]; }
  std::uint32_t choice_end(std::uint32_t p) const { return choice_begin_[p + 1]; }
  // Transitions of choice c; a choice with none is an absorbing self-loop (the run stays).
  std::uint32_t trans_begin(std::uint32_t c) const { return trans_begin_[c]; }
  std::uint32_t trans_end(std::uint32_t c) const { return trans_begin_[c + 1]; }
  std::uint32_t trans_target(std::uint32_t t) const { return trans_target_[t]; }
  double trans_probability(std::uint32_t t) const { return trans_p_[t]; }
  double energy_j(std::uint32_t c) const { return energy_j_[c]; }
  double energy_loc_j(std::uint32_t c) const { return energy_loc_j_[c]; }
  double duration_s(std::uint32_t c) const { return duration_s_[c]; }

  // Back to the MDP: state id of a position, and the choice's index within its state.
  StateId state_of(std::uint32_t p) const { return state_of_[p]; }
  std::uint32_t position_of(StateId s) const { return position_of_[s]; }
  std::uint32_t choice_state(std::uint32_t c) const { return choice_state_[c]; }
  std::uint32_t local_index(std::uint32_t c) const { return c - choice_begin_[choice_state_[c]]; }

  const double* energy_data() const { return energy_j_.data(); }
  const double* energy_loc_data() const { return energy_loc_j_.data(); }
  const double* duration_data() const { return duration_s_.data(); }
  const std::vector<double>& trans_probabilities() const { return trans_p_; }
  const std::vector<std::uint32_t>& trans_targets() const { return trans_target_; }

 private:
  std::uint32_t initial_ = 0, coll_ = kNone, targ_ = kNone;
  std::vector<StateId> state_of_;
  std::vector<std::uint32_t> position_of_;
  std::vector<std::uint32_t> choice_begin_;
  std::vector<std::uint32_t> choice_state_;  // position of the choice's state
  std::vector<std::uint32_t> trans_begin_;
  std::vector<std::uint32_t> trans_target_;
  std::vector<double> trans_p_;
  std::vector<double> energy_j_, energy_loc_j_, duration_s_;
};

}  // namespace tradeoff
