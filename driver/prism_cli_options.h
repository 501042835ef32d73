// The command-line options every command that runs PRISM shares (crosscheck, and pareto /
// schedule with --solver prism|prism-games): where the programs are, the timeout, Java memory.
// Kept next to PrismOptions so the commands stay thin and spell the options the same way.
#pragma once

#include <boost/program_options.hpp>

#include "driver/prism_run.h"

namespace tradeoff {

// --prism PATH, --prism-games PATH, --prism-timeout SECONDS (default 600), --prism-javamaxmem
// SIZE (e.g. 4g; default PRISM's own).
void add_prism_options(boost::program_options::options_description& options,
                       PrismOptions& prism);

// Throws InputError (source "command line", field = the option) listing every problem.
void check_prism_options(const PrismOptions& prism);

}  // namespace tradeoff
