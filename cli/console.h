// What a command prints beside its files (docs/outputs.md, "On the terminal"): its tables and
// summary on stdout, notes and warnings on stderr. --quiet keeps warnings, errors and the lines a
// script reads (the verdict, what was written) and drops the rest, progress included.
#pragma once

#include <ostream>
#include <string>

namespace tradeoff::cli {

class Console {
 public:
  explicit Console(bool quiet);

  bool quiet() const { return quiet_; }
  // Tables and summaries on stdout; under --quiet they go nowhere.
  std::ostream& out() const;
  // The lines a script reads (`wrote PATH`, the verdict): stdout, always.
  std::ostream& result() const;
  // Information that changes no result (a drawing skipped for its size): "note: " on stderr,
  // dropped by --quiet.
  void note(const std::string& text) const;
  // A result that may not be what was asked (on-law timeouts, a window that prunes nothing, a
  // route every schedule collides on): "warning: " on stderr, shown even under --quiet.
  static void warning(const std::string& text);

 private:
  bool quiet_;
  mutable std::ostream discard_{nullptr};  // a stream without a buffer drops what it is given
};

}  // namespace tradeoff::cli
