// Line-by-line scan of a PRISM console log. The banner is "PRISM" or "PRISM-games", a line of
// '=' and then "Version: ..."; everything else is matched by line prefix.
#include "driver/prism_log.h"

#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "driver/prism_explicit_files.h"

namespace tradeoff {
namespace {

std::string trim(const std::string& s) {
  const char* space = " \t\r\n";
  auto begin = s.find_first_not_of(space);
  if (begin == std::string::npos) return "";
  auto end = s.find_last_not_of(space);
  return s.substr(begin, end - begin + 1);
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::string PrismLog::program_and_version() const {
  std::string name = program.empty() ? "PRISM" : program;
  return version_line.empty() ? name + " (unknown version)" : name + " " + version_line;
}

PrismLog parse_prism_log(const std::string& text) {
  PrismLog log;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  PrismLogLine previous;        // the last non-empty line before this one
  bool reason_follows = false;  // HotSpot prints its reason on the line after the failure
  while (std::getline(in, raw)) {
    ++number;
    std::string line = trim(raw);
    if (!line.empty()) {
      if (reason_follows) {
        log.jvm_failure = {number, line};
        reason_follows = false;
      }
      if (!log.jvm_failed && line == "Error occurred during initialization of VM") {
        log.jvm_failed = true;
        log.jvm_failure = {number, line};
        reason_follows = true;
      } else if (!log.jvm_failed && starts_with(line, "Error: Could not create the Java Virtual Machine")) {
        // The launcher's reason comes before (e.g. "Invalid maximum heap size: -Xmx99999g").
        log.jvm_failed = true;
        log.jvm_failure = previous.text.empty() ? PrismLogLine{number, line} : previous;
      }
      previous = {number, line};
    }
    // The banner's first line names the program (a wrapper may print a line or two before it).
    if (number <= 3 && log.program.empty() && (line == "PRISM" || line == "PRISM-games")) {
      log.program = line;
      continue;
    }
    if (log.version_line.empty() && starts_with(line, "Version:")) {
      log.version_line = trim(line.substr(8));
      log.version = log.version_line.substr(0, log.version_line.find(' '));
      continue;
    }
    if (starts_with(line, "Error:")) {
      log.errors.push_back({number, trim(line.substr(6))});
    } else if (starts_with(line, "Warning:")) {
      log.warnings.push_back({number, trim(line.substr(8))});
    } else if (starts_with(line, "Result:")) {
      log.results.push_back({number, trim(line.substr(7))});
    } else if (starts_with(line, "Exception in thread")) {
      log.exceptions.push_back({number, line});
    }
    if (line.find("java.lang.OutOfMemoryError") != std::string::npos ||
        starts_with(line, "Error: Out of memory") ||
        line.find("Java heap space") != std::string::npos) {
      log.out_of_memory = true;
    }
  }
  return log;
}

PrismLog read_prism_log(const std::string& path) { return parse_prism_log(read_text_file(path, "PRISM log")); }

}  // namespace tradeoff
