// InputError: the one exception type for bad user input (scenario, CLI, imported files,
// PRISM output). It carries where the problem is (file, line, field) so `main` can print a
// message a user can act on; library code throws it, only `main` catches it. Beside it the
// failures of the outside world: ExternalError (PRISM), EnvironmentError (the system refused).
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

// The system refused what the tool asked of it: a directory that cannot be created, a file that
// cannot be written (no space, no inodes, permission, read-only file system, file size limit), a
// thread that cannot be started. Not the user's input and not a bug: `main` exits with 5. The
// message names the path (or the resource) and the system's reason, strerror(errno).
class EnvironmentError : public std::runtime_error {
 public:
  // "PATH: WHAT: REASON"; `error_number` is an errno value (0: no reason known).
  EnvironmentError(std::string path, const std::string& what, int error_number);
  const std::string& path() const { return path_; }
  int error_number() const { return error_number_; }

 private:
  std::string path_;
  int error_number_;
};

// Another process is writing the output directory this command would write (its lock is held):
// refused before anything is touched, `main` exits with 6.
class OutputBusyError : public std::runtime_error {
 public:
  explicit OutputBusyError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tradeoff
