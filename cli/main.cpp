// Entry point of `tradeoff`: dispatches to a registered subcommand and maps exceptions to exit
// codes (the only place that catches). SIGINT/SIGTERM remove half-written temporaries and staging folders first.
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <unistd.h>

#include <algorithm>

#include "cli/command.h"
#include "common/atomic_file.h"
#include "common/staged_directory.h"
#include "common/input_error.h"

namespace tradeoff::cli {

std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}

}  // namespace tradeoff::cli

namespace {

using namespace tradeoff::cli;

extern "C" void on_signal(int sig) {
  tradeoff::remove_pending_temporaries();
  tradeoff::remove_staged_directories();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void print_usage() {
  auto commands = command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.order < b.order; });
  std::cout << "tradeoff " << TRADEOFF_VERSION
            << " - resource-performance trade-off analysis for mobile robots\n\n"
               "usage: tradeoff <command> [options]    (tradeoff <command> --help for details)\n\n"
               "commands:\n";
  for (const auto& c : commands) {
    std::string name = c.name;
    name.resize(std::max<std::size_t>(name.size(), 12), ' ');
    std::cout << "  " << name << c.summary << "\n";
  }
  std::cout << "\nexit codes: 0 ok, 1 a check failed, 2 bad input or usage, 3 external program "
               "failed (PRISM), 4 internal error,\n            5 the system refused (no space or inodes, "
               "permission, no such directory, a limit), 6 output directory busy\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage();
    return args.empty() ? kInputError : kOk;
  }
  if (args[0] == "--version") {
    std::cout << "tradeoff " << TRADEOFF_VERSION << "\n";
    return kOk;
  }
  const auto& commands = command_registry();
  auto it = std::find_if(commands.begin(), commands.end(),
                         [&](const Command& c) { return c.name == args[0]; });
  if (it == commands.end()) {
    std::cerr << "tradeoff: error: unknown command '" << args[0]
              << "' (see 'tradeoff --help' for the list)\n";
    return kInputError;
  }
  try {
    return it->run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch (const tradeoff::InputError& e) {
    std::cerr << "tradeoff: error: " << e.what() << "\n";
    return kInputError;
  } catch (const tradeoff::ExternalError& e) {
    std::cerr << "tradeoff: error: " << e.what() << "\n";
    return kExternalError;
  } catch (const tradeoff::OutputBusyError& e) {
    std::cerr << "tradeoff: error: " << e.what() << "\n";
    return kOutputBusy;
  } catch (const tradeoff::EnvironmentError& e) {
    std::cerr << "tradeoff: error: " << e.what() << "\n";
    return kEnvironmentError;
  } catch (const std::filesystem::filesystem_error& e) {  // the system refused a file operation
    std::cerr << "tradeoff: error: " << e.path1().string() << ": " << e.code().message() << " (" << e.what()
              << ")\n";
    return kEnvironmentError;
  } catch (const std::bad_alloc&) {  // above the memory the system grants (a limit below --max-memory)
    std::cerr << "tradeoff: error: out of memory: the system refused an allocation; expected a lower "
                 "--max-memory, fewer --particles or --threads, or more memory\n";
    return kEnvironmentError;
  } catch (const std::exception& e) {
    std::cerr << "tradeoff: internal error: " << e.what() << "\n";
    return kInternalError;
  }
}
