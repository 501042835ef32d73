// PrismLog: what one console log of PRISM or PRISM-games says about itself — program and
// version from the banner, `Error:` and `Warning:` lines, `Result:` lines, and signs of a Java
// crash or out-of-memory. Both programs exit 0 after most errors, so these lines, not the exit
// code, decide whether a run worked. Reading the answers out of it is prism_results.h's job.
#pragma once

#include <string>
#include <vector>

namespace tradeoff {

struct PrismLogLine {
  int line = 0;  // 1-based line number in the log
  std::string text;  // the text after the "Error:"/"Warning:"/"Result:" prefix, trimmed
};

struct PrismLog {
  std::string program;     // "PRISM" or "PRISM-games" (first banner line); empty if no banner
  std::string version;     // "4.10.2-dev", "3.2.5-dev"
  std::string version_line;  // the whole value after "Version:", e.g. "3.2.5-dev (based on PRISM 4.10.2-dev)"
  std::vector<PrismLogLine> errors;
  std::vector<PrismLogLine> warnings;
  std::vector<PrismLogLine> results;
  // java.lang.OutOfMemoryError, or PRISM's own out-of-memory messages.
  bool out_of_memory = false;
  // An uncaught Java exception ("Exception in thread ..."): the program crashed.
  std::vector<PrismLogLine> exceptions;
  // The Java virtual machine did not start ("Error occurred during initialization of VM",
  // "Error: Could not create the Java Virtual Machine."): PRISM never ran. `jvm_failure` is the
  // line giving the JVM's reason ("Too small maximum heap", "Invalid maximum heap size: -Xmx..."),
  // or the failure line itself when the JVM gave none.
  bool jvm_failed = false;
  PrismLogLine jvm_failure;

  // "PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)": how outputs record the solver.
  std::string program_and_version() const;
};

PrismLog parse_prism_log(const std::string& text);

// Reads `path` and parses it; throws ExternalError (naming the path) if it cannot be read.
PrismLog read_prism_log(const std::string& path);

}  // namespace tradeoff
