// Steps shared by several subcommands (abstract, export, pareto, run): the abstraction options,
// the output-directory guard (reuse only for the same scenario or with --force), building the
// MDP with progress, writing every export format, and the summary lines.
#pragma once

#include <iosfwd>
#include <string>

#include "abstraction/mdp_builder.h"
#include "abstraction/scenario.h"
#include "abstraction/triangular_mdp.h"
#include "cli/options.h"

namespace tradeoff::cli {

struct AbstractionOptions {
  std::uint64_t particles = 0;  // 0: scenario value
  std::uint64_t seed = 0;
  bool seed_set = false;
  unsigned threads = 0;         // 0: every core
  double max_memory_mb = 0;     // 0: half of physical memory
  bool force = false;
  bool quiet = false;
};

void add_abstraction_options(po::options_description& opts, AbstractionOptions& ab);

// Creates OUT if needed. An existing OUT made from a different scenario (by its hash, kept in
// OUT/scenario.hash) is refused unless `force`; then records this scenario's hash there, unless
// `stamp` is false (`run` stamps its staging folder instead, see write_scenario_stamp).
void prepare_output_directory(const std::string& out_dir, const Scenario& sc, bool force, bool stamp = true);
void write_scenario_stamp(const std::string& dir, const Scenario& sc);

TriangularMdp abstract_scenario(const Scenario& sc, const AbstractionOptions& ab, BuildStats* stats);
// Refuses (InputError) what abstract_scenario would refuse for memory; call it before
// prepare_output_directory so that a refused run leaves no file behind.
void check_abstraction_memory(const Scenario& sc, const AbstractionOptions& ab);

// Every model format of exporters/ into OUT (model.prism, model.props, games, explicit, dot).
void write_all_exports(const TriangularMdp& mdp, const Scenario& sc, const std::string& out_dir);

void print_abstraction_summary(std::ostream& out, const Scenario& sc, const TriangularMdp& mdp,
                               const BuildStats& stats);

}  // namespace tradeoff::cli
