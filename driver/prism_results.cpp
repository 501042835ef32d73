// Hand-written scanners for PRISM's small, fixed result syntaxes (no general parser needed):
// numbers are read with std::from_chars, which is locale-independent and accepts "NaN" and
// "Infinity" as PRISM prints them.
#include "driver/prism_results.h"

#include <charconv>
#include <cctype>
#include <cmath>
#include <fmt/format.h>

#include "common/input_error.h"

namespace tradeoff {
namespace {

// A cursor over text that counts lines for error messages.
class Scanner {
 public:
  Scanner(const std::string& text, std::size_t pos, int line, std::string file, std::string field)
      : text_(text), pos_(pos), line_(line), file_(std::move(file)), field_(std::move(field)) {}

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  char peek() {
    skip_space();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  bool accept(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  bool accept(const std::string& word) {
    skip_space();
    if (text_.compare(pos_, word.size(), word) != 0) return false;
    pos_ += word.size();
    return true;
  }
  void expect(char c, const char* what) {
    if (!accept(c)) fail(fmt::format("expected '{}' {}, found {}", c, what, found()));
  }
  double number() {
    skip_space();
    const char* begin = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    if (begin < end && *begin == '+') ++begin;  // from_chars refuses a leading '+'
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() && ec != std::errc::result_out_of_range) {
      fail(fmt::format("expected a number, found {}", found()));
    }
    pos_ = static_cast<std::size_t>(ptr - text_.data());
    return value;
  }
  [[noreturn]] void fail(const std::string& problem) {
    throw InputError(file_, line_, field_, problem);
  }
  std::string found() {
    skip_space();
    if (pos_ >= text_.size()) return "the end of the text";
    return "'" + text_.substr(pos_, std::min<std::size_t>(20, text_.find('\n', pos_) - pos_)) +
           "'";
  }
  std::size_t pos() const { return pos_; }
  int line() const { return line_; }

 private:
  const std::string& text_;
  std::size_t pos_;
  int line_;
  std::string file_;
  std::string field_;
};

// "[a, b, ...]" or "(a, b, ...)" with the given closing character (opening already consumed).
std::vector<double> tuple(Scanner& in, char close) {
  std::vector<double> values;
  if (in.accept(close)) return values;
  for (;;) {
    values.push_back(in.number());
    if (in.accept(close)) return values;
    in.expect(',', "between the values of a point");
  }
}

void check_dimensions(Scanner& in, std::size_t& dimension, const std::vector<double>& point) {
  if (dimension == 0) dimension = point.size();
  if (point.empty() || point.size() != dimension) {
    in.fail(fmt::format("a point with {} values among points with {}", point.size(), dimension));
  }
}

}  // namespace

bool PrismValue::infeasible() const { return kind == Kind::number && std::isnan(number); }

PrismValue parse_result_value(const std::string& text, const std::string& file, int line) {
  Scanner in(text, 0, line, file, "Result");
  PrismValue value;
  if (in.accept("true")) {
    value.kind = PrismValue::Kind::boolean;
    value.number = 1.0;
  } else if (in.accept("false")) {
    value.kind = PrismValue::Kind::boolean;
    value.number = 0.0;
  } else {
    if (in.peek() == '[') in.fail("a list (Pareto curve or set), where a single number was expected");
    value.number = in.number();
  }
  // Whatever follows is a comment such as "(value in the initial state)" or "(exact ...)".
  if (!in.at_end() && in.peek() != '(') {
    in.fail(fmt::format("unexpected text after the value: {}", in.found()));
  }
  return value;
}

PrismValue single_result(const PrismLog& log, const std::string& log_path) {
  if (log.results.empty()) {
    throw InputError(log_path, 0, "Result", "the log has no 'Result:' line");
  }
  if (log.results.size() > 1) {
    throw InputError(log_path, log.results[1].line, "Result",
                     fmt::format("{} 'Result:' lines where one was expected", log.results.size()));
  }
  return parse_result_value(log.results[0].text, log_path, log.results[0].line);
}

std::vector<std::vector<double>> parse_pareto_list(const std::string& text,
                                                   const std::string& file, int line) {
  Scanner in(text, 0, line, file, "Pareto curve");
  std::vector<std::vector<double>> points;
  in.expect('[', "at the start of a Pareto curve");
  std::size_t dimension = 0;
  if (in.accept(']')) return points;
  for (;;) {
    in.expect('(', "at the start of a point");
    points.push_back(tuple(in, ')'));
    check_dimensions(in, dimension, points.back());
    if (in.accept(']')) break;
    in.expect(',', "between points");
  }
  if (!in.at_end()) in.fail(fmt::format("unexpected text after the curve: {}", in.found()));
  return points;
}

GamesParetoSet parse_games_pareto_set(const std::string& log_text, const std::string& file) {
  const std::string marker = "Resulting Pareto set:";
  auto at = log_text.find(marker);
  if (at == std::string::npos) {
    throw InputError(file, 0, "Pareto set", "the log has no 'Resulting Pareto set:' block");
  }
  if (log_text.find(marker, at + marker.size()) != std::string::npos) {
    throw InputError(file, 0, "Pareto set",
                     "several 'Resulting Pareto set:' blocks where one was expected");
  }
  int line = 1;
  for (std::size_t k = 0; k < at; ++k) line += log_text[k] == '\n';
  Scanner in(log_text, at + marker.size(), line, file, "Pareto set");
  // "maxcorners=7. state 0:" precedes the list.
  if (in.accept("maxcorners=")) {
    in.number();
    in.accept('.');
  }
  if (in.accept("state")) {
    in.number();
    in.expect(':', "after the state index");
  }
  in.expect('[', "at the start of the Pareto set");
  GamesParetoSet set;
  std::size_t dimension = 0;
  while (!in.accept(']')) {
    if (in.at_end()) in.fail("the Pareto set is not closed by ']'");
    bool ray = in.accept("r:");
    in.expect('[', ray ? "after 'r:'" : "at the start of a vertex");
    auto point = tuple(in, ']');
    check_dimensions(in, dimension, point);
    (ray ? set.rays : set.vertices).push_back(std::move(point));
    in.accept(',');  // tolerate separators if a version prints them
  }
  if (set.vertices.empty()) in.fail("the Pareto set has no vertex");
  return set;
}

}  // namespace tradeoff
