#include "exporters/explicit_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "common/input_error.h"

namespace tradeoff::exporters {
namespace {

namespace fs = std::filesystem;

constexpr double kSumTolerance = 1e-9;

// A line split into whitespace-separated tokens, with its 1-based number.
struct Line {
  int number = 0;
  std::vector<std::string> tokens;
  std::string text;
};

class LineReader {
 public:
  LineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  const std::string& name() const { return name_; }

  // Next line that is neither empty nor a '#' comment; comments are collected in comments().
  std::optional<Line> next() {
    std::string text;
    while (std::getline(in_, text)) {
      ++number_;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      const auto first = text.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      if (text[first] == '#') {
        comments_.push_back(text.substr(first));
        continue;
      }
      Line l;
      l.number = number_;
      l.text = text;
      std::istringstream ss(text);
      for (std::string tok; ss >> tok;) l.tokens.push_back(tok);
      return l;
    }
    return std::nullopt;
  }
  const std::vector<std::string>& comments() const { return comments_; }
  int last_line() const { return number_; }

  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(name_, line, "", problem);
  }

  std::uint64_t unsigned_at(const Line& l, std::size_t k, const char* what) const {
    const std::string& t = l.tokens.at(k);
    std::uint64_t v = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range)
      fail(l.number, std::string(what) + " " + t + " is out of range; expected an integer from 0 to 18446744073709551615");
    if (ec != std::errc() || p != t.data() + t.size())
      fail(l.number, std::string("expected ") + what + " (a non-negative integer), found \"" + t + "\"");
    return v;
  }

  // A decimal number, or an exact fraction "k/N" as in PRISM model text.
  double number_at(const Line& l, std::size_t k, const char* what) const {
    const std::string& t = l.tokens.at(k);
    auto parse = [&](const char* b, const char* e, double& v) {
      auto [p, ec] = std::from_chars(b, e, v);
      return ec == std::errc() && p == e;
    };
    double v = 0.0;
    const auto slash = t.find('/');
    bool ok = false;
    if (slash == std::string::npos) {
      ok = parse(t.data(), t.data() + t.size(), v);
    } else {
      double num = 0.0, den = 0.0;
      ok = parse(t.data(), t.data() + slash, num) && parse(t.data() + slash + 1, t.data() + t.size(), den) &&
           den > 0.0;
      v = ok ? num / den : 0.0;
    }
    if (!ok || !std::isfinite(v))
      fail(l.number, std::string("expected ") + what + " (a number), found \"" + t + "\"");
    return v;
  }

 private:
  std::istream& in_;
  std::string name_;
  int number_ = 0;
  std::vector<std::string> comments_;
};

struct Header {
  std::uint64_t states = 0, choices = 0, entries = 0;
  int line = 0;
};

Header read_header(LineReader& r, const char* entries_what) {
  auto l = r.next();
  if (!l) r.fail(r.last_line(), "empty file: expected the header \"states choices " + std::string(entries_what) + "\"");
  if (l->tokens.size() != 3)
    r.fail(l->number, "expected the header \"states choices " + std::string(entries_what) +
                          "\" (an MDP in PRISM's explicit format), found \"" + l->text + "\"");
  Header h;
  h.states = r.unsigned_at(*l, 0, "the number of states");
  h.choices = r.unsigned_at(*l, 1, "the number of choices");
  h.entries = r.unsigned_at(*l, 2, entries_what);
  h.line = l->number;
  if (h.states == 0) r.fail(l->number, "the model has no state");
  if (h.states > 100000000)
    r.fail(l->number, "the header declares " + std::to_string(h.states) +
                          " states, too many for this tool; expected at most 100000000");
  return h;
}

// Lines of the .tra rows of each transition, for messages about cycles.
struct TraResult {
  std::vector<MdpState> states;
  std::vector<std::vector<std::vector<int>>> lines;  // [state][choice][transition]
  std::vector<std::vector<std::string>> names;
  Header header;
};

// Bytes the reader keeps per state, choice and transition of the .tra (counted twice: a vector
// holds up to twice what it uses while it grows), with 16 bytes of allocator overhead per
// allocation.
constexpr std::size_t kHeapBlock = 16;
constexpr std::size_t kStateBytes = 2 * (sizeof(MdpState) + sizeof(std::vector<std::vector<int>>) +
                                         sizeof(std::vector<std::string>));
constexpr std::size_t kChoiceBytes =
    2 * (sizeof(Choice) + sizeof(std::vector<int>) + sizeof(std::string) + 2 * kHeapBlock);
constexpr std::size_t kTransitionBytes = 2 * (sizeof(Transition) + sizeof(int));

std::string mib(double bytes) {
  std::ostringstream s;
  s.precision(4);  // caps below 1 MiB (--max-memory 0.05) stay readable
  s << bytes / (1024.0 * 1024.0);
  return s.str();
}

TraResult read_tra(LineReader& r, std::size_t max_memory_bytes) {
  TraResult res;
  std::size_t kept_bytes = 0;
  auto keep = [&](std::size_t bytes, int line) {
    kept_bytes += bytes;
    if (max_memory_bytes > 0 && kept_bytes > max_memory_bytes)
      r.fail(line, "the model read up to this line already needs " + mib(static_cast<double>(kept_bytes)) +
                       " MiB, above the memory cap of " + mib(static_cast<double>(max_memory_bytes)) +
                       " MiB (--max-memory); expected a smaller model or a larger --max-memory");
  };
  res.header = read_header(r, "transitions");
  const std::uint64_t n = res.header.states;
  // States are added as their rows come (sorted, none skipped), so that a header declaring
  // 10^8 states in a two-line file does not allocate them.
  auto deadlock = [&](std::uint64_t s, int line, const std::string& why) {
    r.fail(line, "state " + std::to_string(s) + " has no transition (a deadlock)" + why);
  };
  std::uint64_t rows = 0, choices = 0;
  long long prev_src = -1, prev_choice = -1;
  int choice_first_line = 0;
  double choice_sum = 0.0;

  auto close_choice = [&](int last_line) {
    if (prev_src < 0) return;
    if (std::fabs(choice_sum - 1.0) > kSumTolerance) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "the probabilities of state " << prev_src << ", choice " << prev_choice << " (lines "
          << choice_first_line << "-" << last_line << ") sum to " << choice_sum << ", not 1";
      r.fail(choice_first_line, msg.str());
    }
  };

  int last_row_line = res.header.line;
  while (auto l = r.next()) {
    if (l->tokens.size() != 4 && l->tokens.size() != 5)
      r.fail(l->number, "expected \"source choice target probability [action]\", found \"" + l->text + "\"");
    const std::uint64_t src = r.unsigned_at(*l, 0, "the source state");
    const std::uint64_t ch = r.unsigned_at(*l, 1, "the choice index");
    const std::uint64_t dst = r.unsigned_at(*l, 2, "the target state");
    const double p = r.number_at(*l, 3, "the probability");
    const std::string action = l->tokens.size() == 5 ? l->tokens[4] : "";
    const std::string range = " (the header declares " + std::to_string(n) + " states, 0.." + std::to_string(n - 1) + ")";
    if (src >= n) r.fail(l->number, "unknown state " + std::to_string(src) + range);
    if (dst >= n) r.fail(l->number, "transition to unknown state " + std::to_string(dst) + range);
    if (p < 0.0 || p > 1.0) r.fail(l->number, "probability " + l->tokens[3] + " is not in [0, 1]");
    const auto s = static_cast<long long>(src);
    const auto c = static_cast<long long>(ch);
    const bool same_choice = s == prev_src && c == prev_choice;
    if (!same_choice) {
      const bool next_choice = s == prev_src && c == prev_choice + 1;
      const bool next_state = s > prev_src && c == 0;
      if (!next_choice && !next_state)
        r.fail(l->number, "rows must be sorted by state, then choice 0, 1, ... (found state " +
                              std::to_string(src) + " choice " + std::to_string(ch) + " after state " +
                              std::to_string(prev_src) + " choice " + std::to_string(prev_choice) + ")");
      close_choice(last_row_line);
      if (src > res.states.size())
        deadlock(res.states.size(), l->number,
                 ": the rows go from state " + std::to_string(prev_src) + " to state " + std::to_string(src));
      keep(kChoiceBytes + action.size() + (src == res.states.size() ? kStateBytes : 0), l->number);
      if (src == res.states.size()) {
        res.states.emplace_back();
        res.lines.emplace_back();
        res.names.emplace_back();
      }
      res.states[src].choices.emplace_back();
      res.lines[src].emplace_back();
      res.names[src].push_back(action);
      choice_first_line = l->number;
      choice_sum = 0.0;
      ++choices;
      prev_src = s;
      prev_choice = c;
    } else if (res.names[src].back() != action) {
      r.fail(l->number, "action \"" + action + "\" differs from \"" + res.names[src].back() +
                            "\" on the other rows of state " + std::to_string(src) + " choice " + std::to_string(ch));
    }
    Choice& choice = res.states[src].choices.back();
    for (const Transition& t : choice.transitions)
      if (t.target == dst)
        r.fail(l->number, "second row for state " + std::to_string(src) + " choice " + std::to_string(ch) +
                              " to state " + std::to_string(dst));
    ++rows;
    last_row_line = l->number;
    choice_sum += p;
    if (p == 0.0) continue;  // PRISM never writes these; they carry nothing
    keep(kTransitionBytes, l->number);
    choice.transitions.push_back(Transition{static_cast<StateId>(dst), 0, p});
    res.lines[src].back().push_back(l->number);
  }
  close_choice(last_row_line);
  if (rows != res.header.entries)
    r.fail(res.header.line, "the header declares " + std::to_string(res.header.entries) +
                                " transitions, the file has " + std::to_string(rows));
  if (choices != res.header.choices)
    r.fail(res.header.line, "the header declares " + std::to_string(res.header.choices) +
                                " choices, the file has " + std::to_string(choices));
  if (res.states.size() < n) deadlock(res.states.size(), res.header.line, "");
  return res;
}

// Cycle check by depth-first search; probability-1 self-loops (absorbing states) are allowed.
void check_acyclic(const TraResult& tra, LineReader& r) {
  const std::size_t n = tra.states.size();
  enum Colour : unsigned char { white, grey, black };
  std::vector<Colour> colour(n, white);
  struct Frame { StateId s; std::size_t c, t; };
  std::vector<StateId> path_of;  // parent pointers for the message
  path_of.assign(n, 0);
  for (StateId root = 0; root < n; ++root) {
    if (colour[root] != white) continue;
    std::vector<Frame> stack{{root, 0, 0}};
    colour[root] = grey;
    while (!stack.empty()) {
      Frame& f = stack.back();
      const MdpState& st = tra.states[f.s];
      if (f.c == st.choices.size()) {
        colour[f.s] = black;
        stack.pop_back();
        continue;
      }
      const Choice& ch = st.choices[f.c];
      if (f.t == ch.transitions.size()) {
        ++f.c;
        f.t = 0;
        continue;
      }
      const StateId u = f.s;
      const std::size_t ci = f.c, ti = f.t++;
      const StateId v = ch.transitions[ti].target;
      if (v == u && ch.transitions.size() == 1) continue;  // absorbing self-loop
      if (colour[v] == grey) {
        std::string cycle = std::to_string(v);
        std::vector<StateId> back;
        for (StateId w = u; w != v; w = path_of[w]) back.push_back(w);
        for (auto it = back.rbegin(); it != back.rend(); ++it) cycle += " -> " + std::to_string(*it);
        cycle += " -> " + std::to_string(v);
        r.fail(tra.lines[u][ci][ti], "this transition closes the cycle " + cycle +
                                         "; tradeoff needs an acyclic MDP (only probability-1 self-loops allowed)");
      }
      if (colour[v] == white) {
        colour[v] = grey;
        path_of[v] = u;
        stack.push_back({v, 0, 0});
      }
    }
  }
}

struct Labels {
  std::optional<StateId> init;
  std::map<std::string, StateId> marked;  // coll, targ, free
};

Labels read_lab(LineReader& r, std::size_t n) {
  auto head = r.next();
  if (!head) r.fail(r.last_line(), "empty label file: expected the declarations 0=\"init\" ...");
  std::map<std::uint64_t, std::string> names;
  for (const std::string& tok : head->tokens) {
    const auto eq = tok.find('=');
    if (eq == std::string::npos || tok.size() < eq + 3 || tok[eq + 1] != '"' || tok.back() != '"')
      r.fail(head->number, "expected label declarations such as 0=\"init\", found \"" + tok + "\"");
    Line one{head->number, {tok.substr(0, eq)}, tok};
    names[r.unsigned_at(one, 0, "a label index")] = tok.substr(eq + 2, tok.size() - eq - 3);
  }
  Labels out;
  std::map<std::string, int> first_line;
  while (auto l = r.next()) {
    if (l->tokens.empty() || l->tokens[0].back() != ':')
      r.fail(l->number, "expected \"state: label indices\", found \"" + l->text + "\"");
    Line st{l->number, {l->tokens[0].substr(0, l->tokens[0].size() - 1)}, l->text};
    const std::uint64_t s = r.unsigned_at(st, 0, "a state index");
    if (s >= n)
      r.fail(l->number, "unknown state " + std::to_string(s) + " (the model has " + std::to_string(n) + " states)");
    int kinds = 0;
    for (std::size_t k = 1; k < l->tokens.size(); ++k) {
      const std::uint64_t idx = r.unsigned_at(*l, k, "a label index");
      auto it = names.find(idx);
      if (it == names.end()) r.fail(l->number, "label index " + std::to_string(idx) + " is not declared on the first line");
      const std::string& name = it->second;
      if (name == "init") {
        if (out.init) r.fail(l->number, "a second initial state (" + std::to_string(s) + "); tradeoff needs exactly one");
        out.init = static_cast<StateId>(s);
      } else if (name == "coll" || name == "targ" || name == "free") {
        if (out.marked.count(name))
          r.fail(l->number, "label \"" + name + "\" marks a second state (" + std::to_string(s) + ", first on line " +
                                std::to_string(first_line[name]) + "); tradeoff needs at most one " + name + " state");
        out.marked[name] = static_cast<StateId>(s);
        first_line[name] = l->number;
        if (++kinds > 1) r.fail(l->number, "state " + std::to_string(s) + " carries two of coll, targ, free");
      }
    }
  }
  if (!out.init) r.fail(r.last_line(), "no state carries the label \"init\"");
  return out;
}

double* reward_field(Choice& c, const std::string& name) {
  if (name == "energy") return &c.energy_j;
  if (name == "energy_loc") return &c.energy_loc_j;
  if (name == "duration") return &c.duration_s;
  return nullptr;
}

std::string reward_structure_name(const std::vector<std::string>& comments) {
  const std::string key = "Reward structure \"";
  for (const std::string& c : comments) {
    const auto at = c.find(key);
    if (at == std::string::npos) continue;
    const auto end = c.find('"', at + key.size());
    if (end != std::string::npos) return c.substr(at + key.size(), end - at - key.size());
  }
  return "";
}

// Reads one .trew, named by its first comment line (else `fallback_name`); only "energy",
// "energy_loc" and "duration" are stored, the others are checked and then ignored.
void read_trew(LineReader& r, std::vector<MdpState>& states, const Header& tra_header,
               const std::string& fallback_name, std::map<std::string, std::string>& seen,
               ExplicitReadInfo& info) {
  const Header h = read_header(r, "rewards");
  std::string name = reward_structure_name(r.comments());
  if (name.empty()) name = fallback_name;
  if (h.states != tra_header.states || h.choices != tra_header.choices)
    r.fail(h.line, "declares " + std::to_string(h.states) + " states and " + std::to_string(h.choices) +
                       " choices, the .tra file " + std::to_string(tra_header.states) + " and " +
                       std::to_string(tra_header.choices));
  Choice probe;
  const bool used = !name.empty() && reward_field(probe, name) != nullptr;
  if (!used) info.rewards_ignored.push_back(name.empty() ? r.name() + " (unnamed)" : name);
  if (used) {
    if (seen.count(name)) r.fail(h.line, "a second reward structure \"" + name + "\" (the first is in " + seen[name] + ")");
    seen[name] = r.name();
    info.rewards_read.push_back(name);
  }
  // Per choice: reward of each transition; a choice's reward is sum_t p_t r_t, which is exactly r
  // when PRISM repeats an action reward r on every transition.
  std::map<std::pair<StateId, std::size_t>, std::vector<std::pair<std::size_t, double>>> per_choice;
  std::uint64_t rows = 0;
  while (auto l = r.next()) {
    if (l->tokens.size() != 4)
      r.fail(l->number, "expected \"source choice target reward\", found \"" + l->text + "\"");
    const std::uint64_t s = r.unsigned_at(*l, 0, "the source state");
    const std::uint64_t c = r.unsigned_at(*l, 1, "the choice index");
    const std::uint64_t d = r.unsigned_at(*l, 2, "the target state");
    const double v = r.number_at(*l, 3, "the reward");
    ++rows;
    if (s >= states.size()) r.fail(l->number, "unknown state " + std::to_string(s));
    if (c >= states[s].choices.size())
      r.fail(l->number, "state " + std::to_string(s) + " has no choice " + std::to_string(c) + " in the .tra file");
    const Choice& ch = states[s].choices[c];
    std::size_t t = 0;
    while (t < ch.transitions.size() && ch.transitions[t].target != d) ++t;
    if (t == ch.transitions.size())
      r.fail(l->number, "state " + std::to_string(s) + " choice " + std::to_string(c) +
                            " has no transition to state " + std::to_string(d) + " in the .tra file");
    if (v < 0.0) r.fail(l->number, "negative reward " + l->tokens[3] + " (costs are non-negative)");
    if (used) per_choice[{static_cast<StateId>(s), c}].push_back({t, v});
  }
  if (rows != h.entries)
    r.fail(h.line, "the header declares " + std::to_string(h.entries) + " rewards, the file has " + std::to_string(rows));
  if (!used) return;
  for (auto& [key, entries] : per_choice) {
    Choice& ch = states[key.first].choices[key.second];
    bool uniform = entries.size() == ch.transitions.size();
    for (const auto& e : entries) uniform = uniform && e.second == entries.front().second;
    double value = 0.0;
    if (uniform) {
      value = entries.front().second;
    } else {
      for (const auto& e : entries) value += ch.transitions[e.first].probability * e.second;
    }
    *reward_field(ch, name) = value;
  }
}

std::string prefix_of(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return (fs::path(path) / "model").string();
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".tra") == 0) return path.substr(0, path.size() - 4);
  return path;
}

// <prefix>.trew, <prefix><digits>.trew, <prefix>-<name>.trew, sorted by file name.
std::vector<std::pair<std::string, std::string>> find_trew(const std::string& prefix) {
  std::vector<std::pair<std::string, std::string>> found;  // (path, name from the file name)
  const fs::path p(prefix);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string base = p.filename().string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string f = entry.path().filename().string();
    if (f.size() < base.size() + 5 || f.compare(0, base.size(), base) != 0 ||
        f.compare(f.size() - 5, 5, ".trew") != 0)
      continue;
    const std::string mid = f.substr(base.size(), f.size() - base.size() - 5);
    const bool digits = std::all_of(mid.begin(), mid.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (digits) found.push_back({entry.path().string(), ""});
    else if (mid.size() > 1 && mid[0] == '-') found.push_back({entry.path().string(), mid.substr(1)});
  }
  std::sort(found.begin(), found.end());
  return found;
}

// The action of a PRISM label "on_NAME" / "sbo_NAME" (tradeoff's export of a model with several
// localization modules, NAME a module name); nothing for any other label.
std::optional<Action> modular_action(const std::string& label) {
  for (const auto& [prefix, action] : {std::pair{"on_", Action::on}, std::pair{"sbo_", Action::sbo}}) {
    const std::string p = prefix;
    if (label.size() > p.size() && label.compare(0, p.size(), p) == 0 && is_module_name(label.substr(p.size())))
      return action;
  }
  return std::nullopt;
}

}  // namespace

TriangularMdp read_explicit_model(const ExplicitSources& src, ExplicitReadInfo* info_out) {
  ExplicitReadInfo info;
  info.tra_path = src.tra_name;
  info.lab_path = src.lab_name;
  LineReader tra_reader(*src.tra, src.tra_name);
  TraResult tra = read_tra(tra_reader, src.max_memory_bytes);
  check_acyclic(tra, tra_reader);

  LineReader lab_reader(*src.lab, src.lab_name);
  const Labels labels = read_lab(lab_reader, tra.states.size());

  std::map<std::string, std::string> seen;
  for (const auto& [stream, name] : src.trew) {
    info.trew_paths.push_back(name);
    LineReader r(*stream, name);
    // A name after "-" in the file name is the fallback when the comment line is missing.
    std::string fallback;
    const std::string file = fs::path(name).filename().string();
    const auto dash = file.rfind('-');
    if (dash != std::string::npos && file.size() > 5 && file.compare(file.size() - 5, 5, ".trew") == 0)
      fallback = file.substr(dash + 1, file.size() - dash - 6);
    read_trew(r, tra.states, tra.header, fallback, seen, info);
  }

  for (std::size_t s = 0; s < tra.states.size(); ++s) {
    MdpState& st = tra.states[s];
    st.i = -1;
    st.j = -1;
    st.reached = 0;
    for (std::size_t c = 0; c < st.choices.size(); ++c) {
      Choice& ch = st.choices[c];
      const std::string& name = tra.names[s][c];
      if (auto a = action_from_name(name)) {
        ch.action = *a;
      } else if (const auto modular = modular_action(name)) {
        ch.action = *modular;  // on_NAME / sbo_NAME of a model with several modules
      } else {
        const bool self = ch.transitions.size() == 1 && ch.transitions[0].target == s;
        ch.action = self ? Action::stay : Action::end;
      }
    }
  }
  for (const auto& [name, s] : labels.marked)
    tra.states[s].kind = name == "coll" ? StateKind::coll : name == "targ" ? StateKind::targ : StateKind::free;
  info.action_names = tra.names;
  TriangularMdp mdp = TriangularMdp::general(std::move(tra.states), *labels.init);
  const std::string problem = mdp.check();
  if (!problem.empty()) throw InputError(src.tra_name, 0, "", problem);
  if (const auto d = mdp.structure_defect()) {
    std::string field = "state " + std::to_string(d->state);
    if (d->choice >= 0) field += " choice " + std::to_string(d->choice);
    throw InputError(src.tra_name, 0, field, d->problem);
  }
  if (info_out) *info_out = std::move(info);
  return mdp;
}

TriangularMdp read_explicit_model(const std::string& path, ExplicitReadInfo* info, std::size_t max_memory_bytes) {
  const std::string prefix = prefix_of(path);
  auto open = [](const std::string& p, const char* what) {
    auto in = std::make_unique<std::ifstream>(p, std::ios::binary);
    if (!*in) throw InputError(p, 0, "", std::string("cannot open the ") + what + " file (does it exist?)");
    return in;
  };
  auto tra = open(prefix + ".tra", "transition");
  auto lab = open(prefix + ".lab", "label");
  std::vector<std::unique_ptr<std::ifstream>> trews;
  ExplicitSources src{tra.get(), prefix + ".tra", lab.get(), prefix + ".lab", {}, max_memory_bytes};
  const auto found = find_trew(prefix);
  // Without a reward file every energy and duration would silently be 0.
  if (found.empty())
    throw InputError(prefix + "-energy.trew", 0, "",
                     "no reward file next to " + prefix + ".tra; expected " + prefix + "-energy.trew (and -energy_loc, "
                     "-duration, as `tradeoff export` writes them) or PRISM's " + prefix + "1.trew ...");
  for (const auto& [p, name] : found) {
    trews.push_back(open(p, "reward"));
    src.trew.push_back({trews.back().get(), p});
  }
  return read_explicit_model(src, info);
}

}  // namespace tradeoff::exporters
