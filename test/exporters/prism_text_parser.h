// A deliberately small reader of the PRISM model text our exporter writes (not of PRISM's whole
// language): constants, the commands `[a] s=X -> p : (s'=Y) + ...;` and reward items, with
// probabilities kept as exact fractions, so tests can check distributions sum to exactly 1.
#pragma once

#include <cstdint>
#include <map>
#include <numeric>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace tradeoff::test {

struct Fraction {
  std::int64_t num = 0, den = 1;
  Fraction& operator+=(const Fraction& o) {
    const std::int64_t l = std::lcm(den, o.den);
    num = num * (l / den) + o.num * (l / o.den);
    den = l;
    const std::int64_t g = std::gcd(num, den);
    if (g > 1) num /= g, den /= g;
    return *this;
  }
  bool is_one() const { return num == den; }
};

struct ParsedUpdate {
  Fraction p;
  long target = 0;
};
struct ParsedCommand {
  std::string label;
  long state = 0;
  std::vector<ParsedUpdate> updates;  // empty for "-> true"
  bool self_loop_true = false;
};
struct ParsedModel {
  std::string type;  // "mdp" or "smg"
  std::map<std::string, long> constants;
  std::vector<ParsedCommand> commands;
  std::map<std::string, std::string> labels;  // name -> expression
  // reward name -> (label, state) -> value
  std::map<std::string, std::map<std::pair<std::string, long>, double>> rewards;
  std::vector<std::string> players;
  long init = -1, range_max = -1;
};

inline long resolve(const ParsedModel& m, const std::string& v) {
  auto it = m.constants.find(v);
  return it != m.constants.end() ? it->second : std::stol(v);
}

inline Fraction parse_fraction(const std::string& t) {
  const auto slash = t.find('/');
  if (slash == std::string::npos) return Fraction{std::stoll(t), 1};
  return Fraction{std::stoll(t.substr(0, slash)), std::stoll(t.substr(slash + 1))};
}

inline ParsedModel parse_prism_text(const std::string& text) {
  ParsedModel m;
  std::istringstream in(text);
  const std::regex constant(R"(^const int (\w+) = (\d+);.*$)");
  const std::regex var(R"(^\s*s : \[0\.\.(\w+)\] init (\d+);$)");
  const std::regex command(R"(^\s*\[(\w+)\]\s+s=(\w+) -> ([^;]*);(?:\s*//.*)?$)");
  const std::regex update(R"(^\s*(?:([0-9/]+) : )?\(s'=(\w+)\)\s*$)");
  const std::regex label(R"(^label \"(\w+)\" = (.*);.*$)");
  const std::regex reward_head(R"(^rewards \"(\w+)\"$)");
  const std::regex reward_item(R"(^\s*\[(\w+)\]\s+s=(\w+) : (\S+);$)");
  std::string line, in_rewards;
  bool in_player = false;
  std::smatch r;
  while (std::getline(in, line)) {
    if (line == "mdp" || line == "smg") m.type = line;
    else if (std::regex_match(line, r, constant)) m.constants[r[1]] = std::stol(r[2]);
    else if (std::regex_match(line, r, var)) {
      m.range_max = resolve(m, r[1]);
      m.init = std::stol(r[2]);
    } else if (line.rfind("player ", 0) == 0) in_player = true;
    else if (line == "endplayer") in_player = false;
    else if (in_player) {
      std::istringstream ss(line);
      for (std::string tok; std::getline(ss, tok, ',');) {
        tok.erase(0, tok.find_first_not_of(' '));
        m.players.push_back(tok);
      }
    } else if (std::regex_match(line, r, reward_head)) in_rewards = r[1];
    else if (line == "endrewards") in_rewards.clear();
    else if (!in_rewards.empty() && std::regex_match(line, r, reward_item))
      m.rewards[in_rewards][{r[1], resolve(m, r[2])}] = std::stod(r[3]);
    else if (std::regex_match(line, r, label)) m.labels[r[1]] = r[2];
    else if (in_rewards.empty() && std::regex_match(line, r, command)) {
      ParsedCommand c;
      c.label = r[1];
      c.state = resolve(m, r[2]);
      const std::string rhs = r[3];
      if (rhs == "true") {
        c.self_loop_true = true;
      } else {
        std::size_t pos = 0;
        while (pos <= rhs.size()) {
          const auto plus = rhs.find(" + ", pos);
          const std::string part = rhs.substr(pos, plus == std::string::npos ? std::string::npos : plus - pos);
          std::smatch u;
          if (!std::regex_match(part, u, update)) throw std::runtime_error("bad update: " + part);
          c.updates.push_back({u[1].matched ? parse_fraction(u[1]) : Fraction{1, 1}, resolve(m, u[2])});
          if (plus == std::string::npos) break;
          pos = plus + 3;
        }
      }
      m.commands.push_back(c);
    }
  }
  return m;
}

}  // namespace tradeoff::test
