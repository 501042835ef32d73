#include "cli/options.h"

#include <filesystem>
#include <iostream>
#include <thread>

#include "common/input_error.h"

namespace tradeoff::cli {

bool parse_options(const std::string& command, const std::string& usage,
                   const po::options_description& visible,
                   const po::positional_options_description& positional,
                   const std::vector<std::string>& args, po::variables_map& vm) {
  po::options_description all;
  all.add(visible);
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: tradeoff " << command << " " << usage << "\n\n" << visible << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError("command line", 0, command,
                     std::string(e.what()) + " (see 'tradeoff " + command + " --help')");
  }
  return true;
}

unsigned resolve_threads(unsigned requested) {
  if (requested > 0) return requested;
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

void ensure_output_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir, 0, "-o", "exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "-o", "cannot create the output directory: " + ec.message());
}

}  // namespace tradeoff::cli
