// Line-oriented readers; every malformed line is an InputError with its line number, since
// these files come from an external program and may be truncated or from another version.
#include "driver/prism_explicit_files.h"

#include <charconv>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/input_error.h"

namespace tradeoff {
namespace {

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

std::uint64_t to_index(const std::string& word, const std::string& file, int line,
                       const char* field) {
  std::uint64_t value = 0;
  auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || ptr != word.data() + word.size()) {
    throw InputError(file, line, field, fmt::format("expected a state index, found '{}'", word));
  }
  return value;
}

// An adversary line's number: PRISM's LP export writes the choice probability times the
// transition probability, and at some states the unnormalized occupation measure instead (seen on
// a two-module delivery-rover model: 35023.9 and 671.066 for a choice whose transitions are 0.9812
// and 0.0188). action_distributions normalizes per state, so any finite weight >= 0 is read.
double to_weight(const std::string& word, const std::string& file, int line) {
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || ptr != word.data() + word.size() || !(value >= 0.0) || !std::isfinite(value)) {
    throw InputError(file, line, "probability",
                     fmt::format("expected a finite weight >= 0 (a probability, or PRISM's choice probability x "
                                 "transition probability), found '{}'",
                                 word));
  }
  return value;
}

std::vector<std::string> split_tuple(const std::string& inside) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    auto comma = inside.find(',', start);
    parts.push_back(inside.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

}  // namespace

std::string read_text_file(const std::string& path, const char* what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw ExternalError(fmt::format("cannot read the {} file: not a regular file", what), path);
  const std::uintmax_t size = ec ? 0 : std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxPrismOutputBytes)
    throw ExternalError(fmt::format("the {} file is {:.1f} MiB, above the {} MiB this tool reads from PRISM "
                                    "(expected PRISM's output for one of our models)",
                                    what, static_cast<double>(size) / (1024.0 * 1024.0), kMaxPrismOutputBytes >> 20),
                        path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ExternalError(fmt::format("cannot read the {} file", what), path);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

AdversaryFile parse_adversary(const std::string& text, const std::string& file) {
  AdversaryFile adv;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  bool header = false;
  while (std::getline(in, raw)) {
    ++number;
    auto words = split_words(raw);
    if (words.empty() || words[0][0] == '#') continue;  // newer versions write "# ..." headers
    if (!header) {
      if (words.size() != 2) {
        throw InputError(file, number, "header",
                         "expected 'states transitions' (e.g. '7 ?') on the first line");
      }
      adv.state_count = to_index(words[0], file, number, "header");
      header = true;
      continue;
    }
    if (words.size() != 3 && words.size() != 4) {
      throw InputError(file, number, "transition",
                       fmt::format("expected 'source target probability [action]', found {} "
                                   "fields", words.size()));
    }
    AdversaryTransition t;
    t.source = to_index(words[0], file, number, "source");
    t.target = to_index(words[1], file, number, "target");
    t.probability = to_weight(words[2], file, number);
    if (words.size() == 4) t.action = words[3];
    t.line = number;
    if (t.source >= adv.state_count || t.target >= adv.state_count) {
      throw InputError(file, number, "transition",
                       fmt::format("state index out of range (the header says {} states)",
                                   adv.state_count));
    }
    adv.transitions.push_back(std::move(t));
  }
  if (!header) throw InputError(file, 0, "header", "the adversary file is empty");
  return adv;
}

AdversaryFile read_adversary(const std::string& path) {
  return parse_adversary(read_text_file(path, "adversary"), path);
}

std::map<std::uint64_t, std::map<std::string, double>> action_distributions(
    const AdversaryFile& adversary, const std::string& file) {
  std::map<std::uint64_t, std::map<std::string, double>> weights;
  for (const auto& t : adversary.transitions) {
    if (t.action.empty()) {
      throw InputError(file, t.line, "action",
                       "the adversary has no action column (export it with -lp to get the "
                       "randomized strategy with its actions)");
    }
    weights[t.source][t.action] += t.probability;
  }
  for (auto& [state, actions] : weights) {
    double total = 0.0;
    for (const auto& [name, w] : actions) total += w;
    if (!(total > 0.0)) {
      throw InputError(file, 0, "probability",
                       fmt::format("state {} has lines but zero total weight", state));
    }
    for (auto& [name, w] : actions) w /= total;
  }
  return weights;
}

std::optional<std::size_t> StatesFile::variable(const std::string& name) const {
  for (std::size_t k = 0; k < variables.size(); ++k) {
    if (variables[k] == name) return k;
  }
  return std::nullopt;
}

long long StatesFile::integer(std::size_t index, const std::string& name,
                              const std::string& file) const {
  auto position = variable(name);
  if (!position) throw InputError(file, 1, name, "no such variable in the states file");
  if (index >= values.size()) {
    throw InputError(file, 0, name, fmt::format("no state with index {}", index));
  }
  const std::string& text = values[index][*position];
  long long value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    throw InputError(file, static_cast<int>(index) + 2, name,
                     fmt::format("expected an integer, found '{}'", text));
  }
  return value;
}

StatesFile parse_states(const std::string& text, const std::string& file) {
  StatesFile states;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  bool header = false;
  while (std::getline(in, raw)) {
    ++number;
    std::string line;
    for (char c : raw) {
      if (!std::isspace(static_cast<unsigned char>(c))) line += c;
    }
    if (line.empty() || line[0] == '#') continue;  // "# States" header comment
    if (!header) {
      if (line.size() < 2 || line.front() != '(' || line.back() != ')') {
        throw InputError(file, number, "header", "expected '(variable,...)' on the first line");
      }
      states.variables = split_tuple(line.substr(1, line.size() - 2));
      header = true;
      continue;
    }
    auto colon = line.find(':');
    if (colon == std::string::npos || line.size() < colon + 3 || line[colon + 1] != '(' ||
        line.back() != ')') {
      throw InputError(file, number, "state", "expected 'index:(value,...)'");
    }
    auto index = to_index(line.substr(0, colon), file, number, "state");
    if (index != states.values.size()) {
      throw InputError(file, number, "state",
                       fmt::format("state {} where state {} was expected next", index,
                                   states.values.size()));
    }
    auto values = split_tuple(line.substr(colon + 2, line.size() - colon - 3));
    if (values.size() != states.variables.size()) {
      throw InputError(file, number, "state",
                       fmt::format("{} values for {} variables", values.size(),
                                   states.variables.size()));
    }
    states.values.push_back(std::move(values));
  }
  if (!header) throw InputError(file, 0, "header", "the states file is empty");
  return states;
}

StatesFile read_states(const std::string& path) {
  return parse_states(read_text_file(path, "states"), path);
}

}  // namespace tradeoff
