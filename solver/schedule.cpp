#include "solver/schedule.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/input_error.h"

namespace tradeoff {
namespace {

int action_column(Action a) {
  for (std::size_t k = 0; k < Schedule::kActions.size(); ++k)
    if (Schedule::kActions[k] == a) return static_cast<int>(k);
  return -1;
}

}  // namespace

Schedule::Schedule(int n_waypoints) : n_(n_waypoints) {
  if (n_waypoints < 1) throw std::invalid_argument("a schedule needs at least one waypoint");
  p_.assign(static_cast<std::size_t>(n_ + 1) * (n_ + 2) / 2, std::array<double, 4>{0, 0, 0, 0});
}

std::size_t Schedule::index(int i, int j) const {
  if (i < 0 || i > n_ || j < 0 || j > i) throw std::out_of_range("no state s_i^j in this schedule");
  return static_cast<std::size_t>(i) * (i + 1) / 2 + j;
}

double Schedule::probability(int i, int j, Action a) const {
  const int c = action_column(a);
  return c < 0 ? 0.0 : p_[index(i, j)][c];
}

void Schedule::set_probability(int i, int j, Action a, double p) {
  const int c = action_column(a);
  if (c < 0) throw std::invalid_argument("a schedule has no probability for this action");
  p_[index(i, j)][c] = p;
}

void Schedule::set_line(int i, int j, int line, const std::string& source) {
  if (line_.empty()) line_.assign(p_.size(), 0);
  line_[index(i, j)] = line;
  source_ = source;
}

bool Schedule::is_deterministic(int i, int j) const {
  for (double p : p_[index(i, j)])
    if (p > 1.0 - 1e-12) return true;
  return false;
}

Action Schedule::likeliest(int i, int j) const {
  const auto& d = p_[index(i, j)];
  std::size_t best = 0;
  for (std::size_t k = 1; k < d.size(); ++k)
    if (d[k] > d[best]) best = k;
  return kActions[best];
}

Schedule schedule_from_policy(const TriangularMdp& mdp, const Policy& policy) {
  if (!mdp.is_triangular()) throw std::invalid_argument("a Schedule needs a triangular MDP");
  Schedule s(mdp.waypoints());
  for (StateId id = 0; id < mdp.state_count(); ++id) {
    const MdpState& st = mdp.state(id);
    if (st.kind != StateKind::decision) continue;
    for (std::size_t k = 0; k < st.choices.size(); ++k)
      if (action_column(st.choices[k].action) >= 0)
        s.set_probability(st.i, st.j, st.choices[k].action,
                          s.probability(st.i, st.j, st.choices[k].action) + policy.probability(id, k));
  }
  return s;
}

Policy policy_from_schedule(const TriangularMdp& mdp, const Schedule& schedule) {
  if (!mdp.is_triangular()) throw std::invalid_argument("a Schedule needs a triangular MDP");
  if (schedule.waypoints() != mdp.waypoints())
    throw InputError("schedule", 0, "waypoints",
                     "the schedule has " + std::to_string(schedule.waypoints()) +
                         " waypoints, the MDP " + std::to_string(mdp.waypoints()));
  Policy policy(mdp);
  for (StateId id = 0; id < mdp.state_count(); ++id) {
    const MdpState& st = mdp.state(id);
    if (st.kind != StateKind::decision) {
      policy.set(id, 0, 1.0);
      continue;
    }
    double covered = 0.0;
    for (std::size_t k = 0; k < st.choices.size(); ++k) {
      const double p = schedule.probability(st.i, st.j, st.choices[k].action);
      policy.set(id, k, p);
      covered += p;
    }
    double total = 0.0;
    for (double p : schedule.distribution(st.i, st.j)) total += p;
    const std::string where = "s_" + std::to_string(st.i) + "^" + std::to_string(st.j);
    const std::string source = schedule.source().empty() ? "schedule" : schedule.source();
    const int line = schedule.line(st.i, st.j);
    if (std::abs(total - 1.0) > 1e-9)
      throw InputError(source, line, where, "probabilities sum to " + std::to_string(total) + ", not 1");
    if (std::abs(covered - total) > 1e-9) {
      std::string offered;
      for (const Choice& c : st.choices) offered += std::string(offered.empty() ? "" : ", ") + action_name(c.action);
      for (Action a : Schedule::kActions) {
        const double p = schedule.probability(st.i, st.j, a);
        bool offers = false;
        for (const Choice& c : st.choices) offers = offers || c.action == a;
        if (p > 0.0 && !offers)
          throw InputError(source, line, action_name(a),
                           "row i=" + std::to_string(st.i) + ", j=" + std::to_string(st.j) + " gives probability " +
                               (std::ostringstream() << p).str() + " to " + action_name(a) + ", which " + where +
                               " does not offer; it offers " + offered);
      }
      throw InputError(source, line, where, "gives probability to an action the MDP does not offer there");
    }
  }
  return policy;
}

ObjectiveValues evaluate_schedule(const TriangularMdp& mdp, const Schedule& schedule) {
  return evaluate_policy(mdp, policy_from_schedule(mdp, schedule));
}

void write_schedule_csv(const Schedule& schedule, std::ostream& out) {
  out << "i,j,on,off,sbo,end\n";
  out << std::setprecision(17);
  for (int i = 0; i <= schedule.waypoints(); ++i)
    for (int j = 0; j <= i; ++j) {
      out << i << ',' << j;
      for (double p : schedule.distribution(i, j)) out << ',' << p;
      out << '\n';
    }
}

void write_schedule_csv(const Schedule& schedule, const std::string& path) {
  AtomicFile f(path);
  write_schedule_csv(schedule, f.stream());
  f.commit();
}

Schedule read_schedule_csv(std::istream& in, const std::string& source_name) {
  std::string line;
  int line_no = 0;
  auto next_line = [&]() -> bool {
    while (std::getline(in, line)) {
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      return true;
    }
    return false;
  };
  if (!next_line()) throw InputError(source_name, 0, "header", "empty file, expected \"i,j,on,off,sbo,end\"");
  if (line != "i,j,on,off,sbo,end")
    throw InputError(source_name, line_no, "header", "expected \"i,j,on,off,sbo,end\", got \"" + line + "\"");
  struct Row {
    int i, j, line;
    std::array<double, 4> p;
  };
  std::vector<Row> rows;
  int n = -1;
  while (next_line()) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != 6)
      throw InputError(source_name, line_no, "row", "expected 6 comma-separated values, got " +
                                                        std::to_string(cells.size()));
    Row r{};
    r.line = line_no;
    static const char* names[] = {"i", "j", "on", "off", "sbo", "end"};
    for (int c = 0; c < 6; ++c) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[c].size() || !std::isfinite(v))
        throw InputError(source_name, line_no, names[c], "expected a number, got \"" + cells[c] + "\"");
      if (c < 2) {
        if (v < 0 || v != std::floor(v) || v > 100000)
          throw InputError(source_name, line_no, names[c], "expected an integer 0..100000");
        (c == 0 ? r.i : r.j) = static_cast<int>(v);
      } else {
        if (v < 0.0 || v > 1.0 + 1e-12)
          throw InputError(source_name, line_no, names[c], "expected a probability in [0, 1]");
        r.p[c - 2] = v;
      }
    }
    if (r.j > r.i) throw InputError(source_name, line_no, "j", "expected j <= i");
    const double total = r.p[0] + r.p[1] + r.p[2] + r.p[3];
    if (std::abs(total - 1.0) > 1e-9)
      throw InputError(source_name, line_no, "row", "probabilities sum to " + std::to_string(total) + ", not 1");
    n = std::max(n, r.i);
    if (rows.size() == kMaxScheduleRows)
      throw InputError(source_name, line_no, "row",
                       "more than " + std::to_string(kMaxScheduleRows) +
                           " rows (the states of 2000 waypoints, the most a scenario has)");
    rows.push_back(r);
  }
  if (n < 1) throw InputError(source_name, line_no, "rows", "expected rows for i = 0..n with n >= 1");
  auto missing_row = [&](int i, int j) {
    return InputError(source_name, 0, "rows",
                      "no row for i=" + std::to_string(i) + ", j=" + std::to_string(j) +
                          " (every 0 <= j <= i <= " + std::to_string(n) + " is needed)");
  };
  // Too few rows for the triangle up to n (one row "100000,..." would otherwise allocate n^2/2
  // entries): name the first missing one without allocating.
  if (rows.size() < static_cast<std::size_t>(n + 1) * (n + 2) / 2) {
    std::set<std::pair<int, int>> have;
    for (const Row& r : rows) have.emplace(r.i, r.j);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= i; ++j)
        if (!have.count({i, j})) throw missing_row(i, j);
  }
  Schedule s(n);
  std::vector<char> seen(static_cast<std::size_t>(n + 1) * (n + 2) / 2, 0);
  for (const Row& r : rows) {
    const std::size_t k = static_cast<std::size_t>(r.i) * (r.i + 1) / 2 + r.j;
    if (seen[k]) throw InputError(source_name, r.line, "row", "state (i, j) listed twice");
    seen[k] = 1;
    for (std::size_t a = 0; a < 4; ++a) s.set_probability(r.i, r.j, Schedule::kActions[a], r.p[a]);
    s.set_line(r.i, r.j, r.line, source_name);
  }
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= i; ++j)
      if (!seen[static_cast<std::size_t>(i) * (i + 1) / 2 + j]) throw missing_row(i, j);
  return s;
}

Schedule read_schedule_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the schedule file");
  return read_schedule_csv(in, path);
}

}  // namespace tradeoff
