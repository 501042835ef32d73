// one_line_text: text that comes from an input (a scenario or obstacle name, a file name, a
// version string read back from mdp.json) made safe to write inside one line of a generated
// file: a comment of a PRISM model or properties file, DOT, CSV, gnuplot data or a Markdown
// report. Used by the writers as a second line of defence; the scenario loader refuses such
// names in the first place. Text without control characters is returned unchanged.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace tradeoff {

// True for the ASCII control characters (0x00-0x1f, 0x7f): newline, carriage return, tab, ...
inline bool is_control_character(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x20 || u == 0x7f;
}

// Index of the first control character of `text`, or std::string_view::npos.
inline std::size_t find_control_character(std::string_view text) {
  for (std::size_t k = 0; k < text.size(); ++k)
    if (is_control_character(text[k])) return k;
  return std::string_view::npos;
}

// `text` with every control character written as \xHH (a newline becomes the four characters
// \x0a), so that it cannot end a comment line or start a new statement.
inline std::string one_line_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (!is_control_character(c)) {
      out += c;
      continue;
    }
    char buf[5];
    std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
    out += buf;
  }
  return out;
}

// One CSV field: one_line_text, quoted (RFC 4180, quotes doubled) when it holds a comma or a
// quote. Unchanged otherwise.
inline std::string csv_field(std::string_view text) {
  const std::string line = one_line_text(text);
  if (line.find_first_of(",\"") == std::string::npos) return line;
  std::string out = "\"";
  for (char c : line) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Text for a Markdown table cell or heading: one_line_text with '|' escaped. Unchanged otherwise.
inline std::string markdown_text(std::string_view text) {
  std::string out;
  for (char c : one_line_text(text)) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace tradeoff
