// InputError: the one exception type for bad user input (scenario, CLI, imported files,
// PRISM output). It carries where the problem is (file, line, field) so `main` can print a
// message a user can act on; library code throws it, only `main` catches it.
#pragma once

#include <stdexcept>
#include <string>

namespace tradeoff {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 means "no line known".
  InputError(std::string file, int line, std::string field, std::string problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string problem_;
};

// An expected failure of the outside world (an external program missing, crashed, timed out):
// not the user's input and not a bug. `log_path` names the file with the details, if any.
class ExternalError : public std::runtime_error {
 public:
  ExternalError(std::string message, std::string log_path = "");
  const std::string& log_path() const { return log_path_; }

 private:
  std::string log_path_;
};

}  // namespace tradeoff
