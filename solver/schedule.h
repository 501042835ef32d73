// Schedule: a randomized memoryless localization schedule of a triangular MDP,
// pi(a | s_i^j) for a in {on, off, sbo, end}, keyed by (decision point i, last localized j).
// This is what the solver hands to everyone else: `tradeoff schedule` writes it as schedule.csv
// (docs/solver.md), `simulate` reads it back with read_schedule_csv and draws the action at
// each decision point; evaluate_schedule gives its exact objective values on an MDP.
#pragma once

#include <array>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"
#include "solver/policy.h"

namespace tradeoff {

class Schedule {
 public:
  // The actions a schedule can take, in schedule.csv's column order.
  static constexpr std::array<Action, 4> kActions = {Action::on, Action::off, Action::sbo, Action::end};

  Schedule() = default;
  // All probabilities zero for every (i, j), 0 <= j <= i <= n.
  explicit Schedule(int n_waypoints);

  int waypoints() const { return n_; }
  // pi(a | s_i^j); 0 for an action that is not one of kActions. Throws std::out_of_range for
  // (i, j) outside the triangle.
  double probability(int i, int j, Action a) const;
  void set_probability(int i, int j, Action a, double p);
  // Probabilities of on, off, sbo, end at s_i^j.
  const std::array<double, 4>& distribution(int i, int j) const { return p_.at(index(i, j)); }
  // True when one action has probability 1 (up to 1e-12).
  bool is_deterministic(int i, int j) const;
  // The most probable action at s_i^j (the first of kActions on ties).
  Action likeliest(int i, int j) const;

  // Where the schedule was read from, for messages: the file and the line of each row (0 when
  // unknown, e.g. for a schedule computed in memory).
  const std::string& source() const { return source_; }
  int line(int i, int j) const { return line_.empty() ? 0 : line_[index(i, j)]; }
  void set_line(int i, int j, int line, const std::string& source);

 private:
  std::size_t index(int i, int j) const;
  int n_ = 0;
  std::vector<std::array<double, 4>> p_;
  std::string source_;
  std::vector<int> line_;
};

// Policy (per MDP choice) <-> Schedule (per (i, j) and action) on a triangular MDP. The
// conversion to a Policy throws InputError if the schedule gives positive probability to an
// action the MDP does not offer at that state (naming the row's file and line, and the actions
// the state offers), or if a distribution does not sum to 1 (1e-9).
Schedule schedule_from_policy(const TriangularMdp& mdp, const Policy& policy);
Policy policy_from_schedule(const TriangularMdp& mdp, const Schedule& schedule);

// All five objectives of the schedule on the MDP, by one forward pass.
ObjectiveValues evaluate_schedule(const TriangularMdp& mdp, const Schedule& schedule);

// schedule.csv: header "i,j,on,off,sbo,end", one row per (i, j) in order, probabilities with 17
// significant digits. The reader checks the header, every row (ranges, duplicates, missing
// rows, each distribution summing to 1 within 1e-9) and throws InputError with the line. It
// reads at most kMaxScheduleRows rows, the triangle of a scenario's most waypoints (2000), so
// that what it keeps (about 50 bytes a row) stays near 100 MB whatever the file's size.
inline constexpr std::size_t kMaxScheduleRows = std::size_t{2001} * 2002 / 2;
void write_schedule_csv(const Schedule& schedule, std::ostream& out);
void write_schedule_csv(const Schedule& schedule, const std::string& path);  // atomic
Schedule read_schedule_csv(std::istream& in, const std::string& source_name);
Schedule read_schedule_csv(const std::string& path);

}  // namespace tradeoff
