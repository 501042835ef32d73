#include "solver/schedule.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "common/atomic_file.h"
#include "common/input_error.h"

namespace tradeoff {

Schedule::Schedule(int n_waypoints, std::vector<std::string> module_names)
    : n_(n_waypoints),
      modules_(module_names.empty() ? 1 : static_cast<int>(module_names.size())),
      module_names_(std::move(module_names)) {
  if (n_waypoints < 1) throw std::invalid_argument("a schedule needs at least one waypoint");
  if (module_names_.size() == 1) throw std::invalid_argument("a one-module schedule names no module");
  for (const std::string& name : module_names_)
    if (!is_module_name(name)) throw std::invalid_argument("a module name must be an identifier: " + name);
  p_.assign(line_count_of(n_) * static_cast<std::size_t>(columns()), 0.0);
}

std::size_t Schedule::line_count_of(int n) const {
  const auto rows = static_cast<std::size_t>(n) + 1;
  return rows + static_cast<std::size_t>(modules_) * rows * (rows - 1) / 2;
}

std::size_t Schedule::index(int i, int j, int m) const {
  if (i < 0 || i > n_ || j < 0 || j > i) throw std::out_of_range("no state s_i^j in this schedule");
  if (m < 0 || m >= modules_ || (j == 0 && m != 0)) throw std::out_of_range("no state s_i^{j,m} in this schedule");
  const auto ii = static_cast<std::size_t>(i);
  const std::size_t row_start = ii + static_cast<std::size_t>(modules_) * ii * (ii == 0 ? 0 : ii - 1) / 2;
  return row_start + (j == 0 ? 0
                             : 1 + static_cast<std::size_t>(j - 1) * static_cast<std::size_t>(modules_) +
                                   static_cast<std::size_t>(m));
}

ScheduleChoice Schedule::column_choice(int c) const {
  if (c < 0 || c >= columns()) throw std::out_of_range("no such schedule column");
  if (c < modules_) return {Action::on, c};
  if (c == modules_) return {Action::off, 0};
  if (c < 2 * modules_ + 1) return {Action::sbo, c - modules_ - 1};
  return {Action::end, 0};
}

int Schedule::column(Action a, int module) const {
  const bool modular = a == Action::on || a == Action::sbo;
  if (modular && (module < 0 || module >= modules_)) return -1;
  switch (a) {
    case Action::on: return module;
    case Action::off: return modules_;
    case Action::sbo: return modules_ + 1 + module;
    case Action::end: return 2 * modules_ + 1;
    case Action::stay: return -1;
  }
  return -1;
}

std::string Schedule::choice_label(const ScheduleChoice& c) const {
  const char* name = action_name(c.action);
  if (modules_ < 2 || (c.action != Action::on && c.action != Action::sbo)) return name;
  return std::string(name) + ":" + module_names_.at(static_cast<std::size_t>(c.module));
}

std::string Schedule::column_label(int c) const { return choice_label(column_choice(c)); }

std::string Schedule::state_label(int i, int j, int m) const {
  std::string label = "s_" + std::to_string(i) + "^" + std::to_string(j);
  if (modules_ >= 2 && j >= 1) label += "," + module_names_.at(static_cast<std::size_t>(m));
  return label;
}

double Schedule::probability(int i, int j, int m, Action a, int module) const {
  const std::size_t r = index(i, j, m);
  const int c = column(a, module);
  return c < 0 ? 0.0 : p_[r * static_cast<std::size_t>(columns()) + static_cast<std::size_t>(c)];
}

void Schedule::set_probability(int i, int j, int m, Action a, int module, double p) {
  const std::size_t r = index(i, j, m);
  const int c = column(a, module);
  if (c < 0) throw std::invalid_argument("a schedule has no probability for this action or module");
  p_[r * static_cast<std::size_t>(columns()) + static_cast<std::size_t>(c)] = p;
}

std::span<const double> Schedule::row(int i, int j, int m) const {
  const auto w = static_cast<std::size_t>(columns());
  return std::span<const double>(p_).subspan(index(i, j, m) * w, w);
}

std::array<double, 4> Schedule::distribution(int i, int j) const {
  if (modules_ != 1)
    throw std::logic_error("a schedule of " + std::to_string(modules_) + " modules has no one-module distribution");
  const auto r = row(i, j, 0);
  return {r[0], r[1], r[2], r[3]};
}

void Schedule::set_line(int i, int j, int m, int line, const std::string& source) {
  if (line_.empty()) line_.assign(line_count_of(n_), 0);
  line_[index(i, j, m)] = line;
  source_ = source;
}

bool Schedule::is_deterministic(int i, int j, int m) const {
  for (double p : row(i, j, m))
    if (p > 1.0 - 1e-12) return true;
  return false;
}

ScheduleChoice Schedule::likeliest(int i, int j, int m) const {
  const auto d = row(i, j, m);
  std::size_t best = 0;
  for (std::size_t k = 1; k < d.size(); ++k)
    if (d[k] > d[best]) best = k;
  return column_choice(static_cast<int>(best));
}

Schedule schedule_from_policy(const TriangularMdp& mdp, const Policy& policy) {
  if (!mdp.is_triangular()) throw std::invalid_argument("a Schedule needs a triangular MDP");
  Schedule s(mdp.waypoints(), mdp.modules() >= 2 ? mdp.module_names() : std::vector<std::string>{});
  for (StateId id = 0; id < mdp.state_count(); ++id) {
    const MdpState& st = mdp.state(id);
    if (st.kind != StateKind::decision) continue;
    for (std::size_t k = 0; k < st.choices.size(); ++k) {
      const Choice& c = st.choices[k];
      if (s.column(c.action, c.module) < 0) continue;
      s.set_probability(st.i, st.j, st.m, c.action, c.module,
                        s.probability(st.i, st.j, st.m, c.action, c.module) + policy.probability(id, k));
    }
  }
  return s;
}

namespace {

std::string names_text(const std::vector<std::string>& names) {
  if (names.empty()) return "one unnamed module";
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

Policy policy_from_schedule(const TriangularMdp& mdp, const Schedule& schedule) {
  if (!mdp.is_triangular()) throw std::invalid_argument("a Schedule needs a triangular MDP");
  const std::string source = schedule.source().empty() ? "schedule" : schedule.source();
  if (schedule.waypoints() != mdp.waypoints())
    throw InputError(source, 0, "waypoints",
                     "the schedule has " + std::to_string(schedule.waypoints()) +
                         " waypoints, the MDP " + std::to_string(mdp.waypoints()));
  const std::vector<std::string> mdp_names = mdp.modules() >= 2 ? mdp.module_names() : std::vector<std::string>{};
  if (schedule.module_names() != mdp_names)
    throw InputError(source, 0, "modules",
                     "the schedule's modules are " + names_text(schedule.module_names()) + ", the MDP's " +
                         names_text(mdp_names) + " (in this order)");
  Policy policy(mdp);
  for (StateId id = 0; id < mdp.state_count(); ++id) {
    const MdpState& st = mdp.state(id);
    if (st.kind != StateKind::decision) {
      policy.set(id, 0, 1.0);
      continue;
    }
    double covered = 0.0;
    for (std::size_t k = 0; k < st.choices.size(); ++k) {
      const double p = schedule.probability(st.i, st.j, st.m, st.choices[k].action, st.choices[k].module);
      policy.set(id, k, p);
      covered += p;
    }
    double total = 0.0;
    for (double p : schedule.row(st.i, st.j, st.m)) total += p;
    const std::string where = mdp.state_label(id);
    const int line = schedule.line(st.i, st.j, st.m);
    if (std::abs(total - 1.0) > 1e-9)
      throw InputError(source, line, where, "probabilities sum to " + std::to_string(total) + ", not 1");
    if (std::abs(covered - total) > 1e-9) {
      std::string offered;
      for (const Choice& c : st.choices) offered += std::string(offered.empty() ? "" : ", ") + mdp.action_label(c);
      const std::string row_name = "row i=" + std::to_string(st.i) + ", j=" + std::to_string(st.j) +
                                   (mdp.modules() >= 2 && st.j >= 1 ? ", m=" + mdp.module_names()[static_cast<std::size_t>(st.m)] : "");
      for (int col = 0; col < schedule.columns(); ++col) {
        const ScheduleChoice sc = schedule.column_choice(col);
        const double p = schedule.row(st.i, st.j, st.m)[static_cast<std::size_t>(col)];
        bool offers = false;
        for (const Choice& c : st.choices) offers = offers || (c.action == sc.action && c.module == sc.module);
        const std::string label = schedule.column_label(col);
        if (p > 0.0 && !offers)
          throw InputError(source, line, label,
                           row_name + " gives probability " + (std::ostringstream() << p).str() + " to " + label +
                               ", which " + where + " does not offer; it offers " + offered);
      }
      throw InputError(source, line, where, "gives probability to an action the MDP does not offer there");
    }
  }
  return policy;
}

ObjectiveValues evaluate_schedule(const TriangularMdp& mdp, const Schedule& schedule) {
  return evaluate_policy(mdp, policy_from_schedule(mdp, schedule));
}

namespace {

std::string header_of(const Schedule& s) {
  std::string h = s.modules() >= 2 ? "i,j,m" : "i,j";
  for (int c = 0; c < s.columns(); ++c) h += "," + s.column_label(c);
  return h;
}

// The module names of a header "i,j,m,on:A,...,off,sbo:A,...,end"; throws on any other form.
std::vector<std::string> modules_of_header(const std::string& header, const std::string& source, int line_no) {
  const std::string expected =
      "\"i,j,on,off,sbo,end\" (one module) or \"i,j,m,on:A,on:B,...,off,sbo:A,sbo:B,...,end\" (two or more modules "
      "A, B, ..., in the same order twice)";
  auto refuse = [&](const std::string& why) {
    return InputError(source, line_no, "header", "expected " + expected + ", got \"" + header + "\"" + why);
  };
  std::vector<std::string> cells;
  std::stringstream ss(header);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (cells.size() < 3 || cells[0] != "i" || cells[1] != "j" || cells[2] != "m") throw refuse("");
  std::vector<std::string> names;
  std::size_t c = 3;
  for (; c < cells.size() && cells[c].rfind("on:", 0) == 0; ++c) {
    const std::string name = cells[c].substr(3);
    if (!is_module_name(name))
      throw refuse(": \"" + name + "\" is not a module name (a letter, then letters, digits or _)");
    if (std::find(names.begin(), names.end(), name) != names.end()) throw refuse(": module " + name + " twice");
    names.push_back(name);
  }
  if (names.size() < 2) throw refuse(": a header with m names two or more modules");
  if (c >= cells.size() || cells[c] != "off") throw refuse("");
  ++c;
  for (const std::string& name : names) {
    if (c >= cells.size() || cells[c] != "sbo:" + name) throw refuse(": expected sbo:" + name + " next");
    ++c;
  }
  if (c + 1 != cells.size() || cells[c] != "end") throw refuse("");
  return names;
}

}  // namespace

void write_schedule_csv(const Schedule& schedule, std::ostream& out) {
  out << header_of(schedule) << '\n';
  out << std::setprecision(17);
  const bool modular = schedule.modules() >= 2;
  schedule.for_each_row([&](int i, int j, int m) {
    out << i << ',' << j;
    if (modular) out << ',' << (j == 0 ? std::string("-") : schedule.module_names()[static_cast<std::size_t>(m)]);
    for (double p : schedule.row(i, j, m)) out << ',' << p;
    out << '\n';
  });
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
  std::vector<std::string> modules;  // empty: one module
  if (line != "i,j,on,off,sbo,end") {
    if (line.rfind("i,j,m,", 0) != 0)
      throw InputError(source_name, line_no, "header", "expected \"i,j,on,off,sbo,end\", got \"" + line + "\"");
    modules = modules_of_header(line, source_name, line_no);
  }
  const int k_modules = modules.empty() ? 1 : static_cast<int>(modules.size());
  const bool modular = k_modules >= 2;
  const int width = 2 * k_modules + 2;
  const std::size_t cells_per_row = static_cast<std::size_t>(width) + (modular ? 3 : 2);
  std::vector<std::string> names = {"i", "j"};
  if (modular) names.push_back("m");
  {
    const Schedule columns_of(1, modules);
    for (int c = 0; c < width; ++c) names.push_back(columns_of.column_label(c));
  }
  struct Row {
    int i, j, m, line;
  };
  std::vector<Row> rows;
  std::vector<double> probabilities;  // `width` a row, flat: about 50 bytes a one-module row
  int n = -1;
  std::vector<double> row_p(static_cast<std::size_t>(width), 0.0);
  while (next_line()) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != cells_per_row)
      throw InputError(source_name, line_no, "row",
                       "expected " + std::to_string(cells_per_row) + " comma-separated values, got " +
                           std::to_string(cells.size()));
    Row r{0, 0, 0, line_no};
    std::vector<double>& p = row_p;
    std::string m_cell;
    for (std::size_t c = 0; c < cells_per_row; ++c) {
      if (modular && c == 2) {
        m_cell = cells[c];
        continue;
      }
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
        p[c - (modular ? 3 : 2)] = v;
      }
    }
    if (r.j > r.i) throw InputError(source_name, line_no, "j", "expected j <= i");
    if (modular) {
      if (r.j == 0) {
        if (m_cell != "-")
          throw InputError(source_name, line_no, "m",
                           "expected \"-\" for j = 0 (no module localized the robot yet), got \"" + m_cell + "\"");
      } else {
        const auto at = std::find(modules.begin(), modules.end(), m_cell);
        if (at == modules.end())
          throw InputError(source_name, line_no, "m",
                           "expected one of the header's modules " + names_text(modules) + ", got \"" + m_cell + "\"");
        r.m = static_cast<int>(at - modules.begin());
      }
    }
    double total = 0.0;
    for (double x : p) total += x;
    if (std::abs(total - 1.0) > 1e-9)
      throw InputError(source_name, line_no, "row", "probabilities sum to " + std::to_string(total) + ", not 1");
    n = std::max(n, r.i);
    if (rows.size() == kMaxScheduleRows)
      throw InputError(source_name, line_no, "row",
                       "more than " + std::to_string(kMaxScheduleRows) +
                           " rows (the states of 2000 waypoints, the most a scenario has)");
    rows.push_back(r);
    probabilities.insert(probabilities.end(), p.begin(), p.end());
  }
  if (n < 1) throw InputError(source_name, line_no, "rows", "expected rows for i = 0..n with n >= 1");
  auto missing_row = [&](int i, int j, int m) {
    return InputError(source_name, 0, "rows",
                      "no row for i=" + std::to_string(i) + ", j=" + std::to_string(j) +
                          (modular && j >= 1 ? ", m=" + modules[static_cast<std::size_t>(m)] : "") +
                          " (every 0 <= j <= i <= " + std::to_string(n) +
                          (modular ? " and every module for j >= 1" : "") + " is needed)");
  };
  const std::size_t needed = static_cast<std::size_t>(n + 1) +
                             static_cast<std::size_t>(k_modules) * static_cast<std::size_t>(n + 1) * n / 2;
  // Too few rows for the triangle up to n (one row "100000,..." would otherwise allocate n^2/2
  // entries): name the first missing one without allocating.
  if (rows.size() < needed) {
    std::set<std::tuple<int, int, int>> have;
    for (const Row& r : rows) have.emplace(r.i, r.j, r.m);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= i; ++j)
        for (int m = 0; m < (j == 0 ? 1 : k_modules); ++m)
          if (!have.count({i, j, m})) throw missing_row(i, j, m);
  }
  Schedule s(n, modules);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    if (s.line(r.i, r.j, r.m) != 0)
      throw InputError(source_name, r.line, "row",
                       std::string(modular ? "state (i, j, m)" : "state (i, j)") + " listed twice");
    for (int c = 0; c < width; ++c) {
      const ScheduleChoice sc = s.column_choice(c);
      s.set_probability(r.i, r.j, r.m, sc.action, sc.module, probabilities[k * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)]);
    }
    s.set_line(r.i, r.j, r.m, r.line, source_name);
  }
  s.for_each_row([&](int i, int j, int m) {
    if (s.line(i, j, m) == 0) throw missing_row(i, j, m);
  });
  return s;
}

Schedule read_schedule_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the schedule file");
  return read_schedule_csv(in, path);
}

}  // namespace tradeoff
