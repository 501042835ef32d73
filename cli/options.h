// Shared command-line helpers: Boost.Program_options parsing that turns its exceptions into
// InputError (field = the option), and the options every command shares (--threads, --quiet).
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

namespace tradeoff::cli {

namespace po = boost::program_options;

// Parses `args` against `visible` (shown in --help) plus `positional`. Returns false if --help
// was given (after printing usage to stdout), true otherwise. A negative value given to an option
// of an unsigned type (--runs -1, --seed -1, --threads -1) is refused with the option's name
// instead of wrapping around, and --threads above kMaxThreads is refused.
bool parse_options(const std::string& command, const std::string& usage,
                   const po::options_description& visible,
                   const po::positional_options_description& positional,
                   const std::vector<std::string>& args, po::variables_map& vm);

// The most worker threads --threads accepts (more would only hit the system's thread limit).
inline constexpr unsigned kMaxThreads = 1024;

// Number of worker threads: the --threads value, or every core when 0. InputError (--threads)
// above kMaxThreads.
unsigned resolve_threads(unsigned requested);

}  // namespace tradeoff::cli
