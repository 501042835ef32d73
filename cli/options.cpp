#include "cli/options.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <iostream>
#include <thread>

#include "common/input_error.h"
#include "common/staged_directory.h"

namespace tradeoff::cli {
namespace {

// Boost converts "-1" to an unsigned option by wrapping it (to 4294967295 or 2^64 - 1), so every
// value given to an option of an unsigned type is checked for a minus sign before it is stored.
template <class T>
bool is_typed(const po::value_semantic* s) {
  return dynamic_cast<const po::typed_value<T>*>(s) != nullptr ||
         dynamic_cast<const po::typed_value<std::vector<T>>*>(s) != nullptr;
}

bool is_unsigned_option(const po::option_description& d) {
  const po::value_semantic* s = d.semantic().get();
  return is_typed<unsigned>(s) || is_typed<unsigned long>(s) || is_typed<unsigned long long>(s) ||
         is_typed<unsigned short>(s);
}

void refuse_negative_unsigned(const std::string& command, const po::options_description& all,
                              const po::parsed_options& parsed) {
  for (const po::option& o : parsed.options) {
    if (o.unregistered || o.string_key.empty()) continue;
    const po::option_description* d = all.find_nothrow(o.string_key, false);
    if (!d || !is_unsigned_option(*d)) continue;
    for (const std::string& v : o.value) {
      const auto first = v.find_first_not_of(" \t");
      if (first != std::string::npos && v[first] == '-')
        throw InputError("command line", 0, "--" + d->long_name(),
                         "expected a non-negative integer, got '" + v + "' (see 'tradeoff " + command +
                             " --help')");
    }
  }
}

// Values that parse but that no option means: NaN or infinity for any number (a loop bound or a
// tolerance would never be reached), a negative memory cap, more threads than kMaxThreads.
void refuse_out_of_range(const std::string& command, const po::variables_map& vm) {
  for (const auto& [name, value] : vm) {
    const double* d = boost::any_cast<double>(&value.value());
    if (d && !std::isfinite(*d))
      throw InputError("command line", 0, "--" + name,
                       "expected a finite number (see 'tradeoff " + command + " --help')");
  }
  if (vm.count("max-memory") && vm["max-memory"].as<double>() < 0)
    throw InputError("command line", 0, "--max-memory", "expected a number of MiB >= 0 (0 = half of physical memory)");
  if (vm.count("threads")) (void)resolve_threads(vm["threads"].as<unsigned>());
  // --particles has no default of its own (absent: the scenario's count), so a 0 given here would
  // silently mean the scenario's value; it is refused instead.
  if (vm.count("particles") && !vm["particles"].defaulted())
    if (const auto* n = boost::any_cast<std::uint64_t>(&vm["particles"].value()); n && *n == 0)
      throw InputError("command line", 0, "--particles",
                       "expected at least 1 particle per belief, got 0 (leave --particles out for the scenario's "
                       "abstraction.particles)");
}

// --wait-lock (for as long as it takes) or --wait-lock-timeout SECONDS, else TRADEOFF_WAIT_LOCK
// (empty or "forever", or SECONDS): how long to wait for another process's lock on an output
// directory.
void apply_lock_wait(const po::variables_map& vm) {
  std::string text, field = "--wait-lock-timeout", source = "command line";
  if (vm.count("wait-lock-timeout")) {
    text = vm["wait-lock-timeout"].as<std::string>();
  } else if (vm.count("wait-lock") && vm["wait-lock"].as<bool>()) {
    text = "forever";
  } else if (const char* env = std::getenv("TRADEOFF_WAIT_LOCK")) {
    text = env;
    field = "TRADEOFF_WAIT_LOCK";
    source = "environment";
  } else {
    return;
  }
  if (text.empty() || text == "forever") {
    set_lock_wait_seconds(std::numeric_limits<double>::infinity());
    return;
  }
  char* end = nullptr;
  const double s = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(s) || s < 0)
    throw InputError(source, 0, field, "expected a number of seconds >= 0" +
                                           std::string(source == "environment" ? ", or empty or \"forever\"" : "") +
                                           "; got '" + text + "'");
  set_lock_wait_seconds(s);
}

}  // namespace

bool parse_options(const std::string& command, const std::string& usage,
                   const po::options_description& visible,
                   const po::positional_options_description& positional,
                   const std::vector<std::string>& args, po::variables_map& vm) {
  po::options_description common("common options");
  common.add_options()
      ("wait-lock", po::bool_switch(),
       "when another tradeoff process is writing the output directory, wait until it is done instead of exit 6 "
       "(TRADEOFF_WAIT_LOCK=forever in the environment does the same)")
      ("wait-lock-timeout", po::value<std::string>()->value_name("SECONDS"),
       "wait so, but at most SECONDS (TRADEOFF_WAIT_LOCK=SECONDS)")
      ("help,h", "show this help");
  po::options_description all;
  all.add(visible);
  all.add(common);
  try {
    const po::parsed_options parsed = po::command_line_parser(args).options(all).positional(positional).run();
    refuse_negative_unsigned(command, all, parsed);
    po::store(parsed, vm);
    if (vm.count("help")) {
      std::cout << "usage: tradeoff " << command << " " << usage << "\n\n" << visible << "\n" << common << "\n";
      return false;
    }
    po::notify(vm);
    refuse_out_of_range(command, vm);
    apply_lock_wait(vm);
  } catch (const po::error& e) {
    throw InputError("command line", 0, command,
                     std::string(e.what()) + " (see 'tradeoff " + command + " --help')");
  }
  return true;
}

unsigned resolve_threads(unsigned requested) {
  if (requested > kMaxThreads)
    throw InputError("command line", 0, "--threads",
                     "expected at most " + std::to_string(kMaxThreads) + " worker threads, got " +
                         std::to_string(requested) + " (0 = every core)");
  if (requested > 0) return requested;
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

}  // namespace tradeoff::cli
