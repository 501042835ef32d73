// Schedule: a randomized memoryless localization schedule of a triangular MDP,
// pi(choice | s_i^{j,m}) keyed by (decision point i, last localized j, by module m), one
// probability per choice kind: on:k for each module k, off, sbo:k for each module k, end. With
// one module this is the paper's pi(a | s_i^j) over {on, off, sbo, end}.
// This is what the solver hands to everyone else: `tradeoff schedule` writes it as schedule.csv
// (docs/solver.md), `simulate` reads it back with read_schedule_csv and draws the action at
// each decision point; evaluate_schedule gives its exact objective values on an MDP.
#pragma once

#include <array>
#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"
#include "solver/objective.h"
#include "solver/policy.h"

namespace tradeoff {

// One column of a schedule: an action and, for on and sbo, the module it switches on (0 else).
struct ScheduleChoice {
  Action action = Action::off;
  int module = 0;
  friend bool operator==(const ScheduleChoice&, const ScheduleChoice&) = default;
};

class Schedule {
 public:
  // The actions of a one-module schedule, in schedule.csv's column order.
  static constexpr std::array<Action, 4> kActions = {Action::on, Action::off, Action::sbo, Action::end};

  Schedule() = default;
  // All probabilities zero for every (i, j, m), 0 <= j <= i <= n, m < K (m = 0 for j = 0).
  // module_names: one identifier per module for K >= 2; empty for one unnamed module (the
  // MDP's module_names()).
  explicit Schedule(int n_waypoints, std::vector<std::string> module_names = {});

  int waypoints() const { return n_; }
  // K, and the modules' names (empty for one module).
  int modules() const { return modules_; }
  const std::vector<std::string>& module_names() const { return module_names_; }

  // The columns of a row: on:0..on:K-1, off, sbo:0..sbo:K-1, end (2K + 2; kActions for K = 1).
  int columns() const { return 2 * modules_ + 2; }
  ScheduleChoice column_choice(int c) const;
  // The column of (action, module); -1 for an action no schedule column holds, or a module out of range.
  int column(Action a, int module) const;
  // "on", "off", "sbo", "end", and "on:NAME" / "sbo:NAME" with K >= 2 (the MDP's action labels).
  std::string column_label(int c) const;
  std::string choice_label(const ScheduleChoice& c) const;
  // Label of a row's state, "s_i^j" or "s_i^j,NAME" with K >= 2 and j >= 1.
  std::string state_label(int i, int j, int m) const;

  // pi(action, module | s_i^{j,m}); 0 for an action no column holds. Throws std::out_of_range
  // for (i, j, m) outside the triangle.
  double probability(int i, int j, int m, Action a, int module) const;
  void set_probability(int i, int j, int m, Action a, int module, double p);
  // The row's probabilities in column order.
  std::span<const double> row(int i, int j, int m) const;
  // True when one choice has probability 1 (up to 1e-12).
  bool is_deterministic(int i, int j, int m) const;
  // The most probable choice at s_i^{j,m} (the first column on ties).
  ScheduleChoice likeliest(int i, int j, int m) const;

  // The one-module forms: m = 0 and module 0 (the only ones of a one-module schedule).
  double probability(int i, int j, Action a) const { return probability(i, j, 0, a, 0); }
  void set_probability(int i, int j, Action a, double p) { set_probability(i, j, 0, a, 0, p); }
  // Probabilities of on, off, sbo, end at s_i^j; throws std::logic_error for K >= 2 (use row()).
  std::array<double, 4> distribution(int i, int j) const;
  bool is_deterministic(int i, int j) const { return is_deterministic(i, j, 0); }
  Action likeliest(int i, int j) const { return likeliest(i, j, 0).action; }

  // Where the schedule was read from, for messages: the file and the line of each row (0 when
  // unknown, e.g. for a schedule computed in memory).
  const std::string& source() const { return source_; }
  int line(int i, int j, int m = 0) const { return line_.empty() ? 0 : line_[index(i, j, m)]; }
  void set_line(int i, int j, int line, const std::string& source) { set_line(i, j, 0, line, source); }
  void set_line(int i, int j, int m, int line, const std::string& source);

  // The rows, in schedule.csv's order (the MDP's state order): (i, 0), then (i, j, m) for
  // j = 1..i, m = 0..K-1.
  template <typename F>
  void for_each_row(F&& f) const {
    for (int i = 0; i <= n_; ++i)
      for (int j = 0; j <= i; ++j)
        for (int m = 0; m < (j == 0 ? 1 : modules_); ++m) f(i, j, m);
  }
  std::size_t row_count() const { return line_count_of(n_); }

 private:
  std::size_t index(int i, int j, int m) const;
  std::size_t line_count_of(int n) const;
  int n_ = 0;
  int modules_ = 1;
  std::vector<std::string> module_names_;
  std::vector<double> p_;  // row-major, columns() per row
  std::string source_;
  std::vector<int> line_;
};

// Policy (per MDP choice) <-> Schedule (per (i, j, m) and choice) on a triangular MDP. The
// conversion to a Policy throws InputError if the schedule's modules are not the MDP's, if it
// gives positive probability to a choice the MDP does not offer at that state (naming the row's
// file and line, and the choices the state offers), or if a distribution does not sum to 1 (1e-9).
Schedule schedule_from_policy(const TriangularMdp& mdp, const Policy& policy);
Policy policy_from_schedule(const TriangularMdp& mdp, const Schedule& schedule);

// All five objectives of the schedule on the MDP, by one forward pass.
ObjectiveValues evaluate_schedule(const TriangularMdp& mdp, const Schedule& schedule);

// schedule.csv: header "i,j,on,off,sbo,end" for one module, one row per (i, j) in order; with
// K >= 2 modules "i,j,m,on:A,on:B,...,off,sbo:A,sbo:B,...,end" (the modules in the MDP's order)
// and one row per (i, j, m), m the module's name or "-" for j = 0. Probabilities with 17
// significant digits. The reader checks the header, every row (ranges, module names,
// duplicates, missing rows, each distribution summing to 1 within 1e-9) and throws InputError
// with the line. It reads at most kMaxScheduleRows rows, the triangle of a scenario's most
// waypoints (2000) for one module, so that what it keeps stays near 100 MB whatever the file's
// size.
inline constexpr std::size_t kMaxScheduleRows = std::size_t{2001} * 2002 / 2;
void write_schedule_csv(const Schedule& schedule, std::ostream& out);
void write_schedule_csv(const Schedule& schedule, const std::string& path);  // atomic
Schedule read_schedule_csv(std::istream& in, const std::string& source_name);
Schedule read_schedule_csv(const std::string& path);

}  // namespace tradeoff
