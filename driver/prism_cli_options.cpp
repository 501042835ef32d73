#include "driver/prism_cli_options.h"

#include "common/input_error.h"

namespace tradeoff {

void add_prism_options(boost::program_options::options_description& options,
                       PrismOptions& prism) {
  namespace po = boost::program_options;
  options.add_options()
      ("prism", po::value(&prism.prism_path),
       "PRISM launcher or installation directory (default: $TRADEOFF_PRISM, then 'prism' in PATH)")
      ("prism-games", po::value(&prism.prism_games_path),
       "PRISM-games launcher or installation directory (default: $TRADEOFF_PRISM_GAMES, then "
       "'prism' in PATH)")
      ("prism-timeout", po::value(&prism.timeout_s)->default_value(600.0),
       "seconds per PRISM run before its process group is killed")
      ("prism-javamaxmem", po::value(&prism.java_max_mem),
       "Java heap for PRISM, passed as -javamaxmem (e.g. 4g)");
}

void check_prism_options(const PrismOptions& prism) {
  std::vector<std::string> problems = validate(prism);
  if (problems.empty()) return;
  std::string joined;
  for (const auto& p : problems) joined += (joined.empty() ? "" : "; ") + p;
  // Each problem starts with its option's name.
  std::string field = problems.front().substr(0, problems.front().find(' '));
  throw InputError("command line", 0, field, joined);
}

}  // namespace tradeoff
