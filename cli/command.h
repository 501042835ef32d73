// Subcommand registry of the `tradeoff` executable. Each cmd_<name>.cpp registers itself with
// TRADEOFF_REGISTER_COMMAND, so adding a subcommand touches no shared file. Commands only parse
// options, call the libraries and print; they throw InputError/ExternalError, `main` maps them.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace tradeoff::cli {

// Exit codes of `tradeoff` (documented in README and --help).
enum ExitCode : int {
  kOk = 0,
  kCheckFailed = 1,   // the command ran but its check failed (e.g. crosscheck differs)
  kInputError = 2,    // bad scenario, file, or command line
  kExternalError = 3, // PRISM missing, crashed or timed out
  kInternalError = 4, // a bug: please report
  kEnvironmentError = 5,  // the system refused: no space or inodes, permission, no such directory, limits
  kOutputBusy = 6,        // another tradeoff process is writing the output directory
};

struct Command {
  std::string name;
  std::string summary;
  int order;  // position in `tradeoff --help`
  std::function<int(const std::vector<std::string>& args)> run;  // args exclude the name
};

std::vector<Command>& command_registry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command c) { command_registry().push_back(std::move(c)); }
};

#define TRADEOFF_CONCAT_INNER(a, b) a##b
#define TRADEOFF_CONCAT(a, b) TRADEOFF_CONCAT_INNER(a, b)
#define TRADEOFF_REGISTER_COMMAND(name, summary, order, fn) \
  static ::tradeoff::cli::CommandRegistrar TRADEOFF_CONCAT(registrar_, __LINE__)( \
      ::tradeoff::cli::Command{name, summary, order, fn})

}  // namespace tradeoff::cli
