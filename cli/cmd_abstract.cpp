// `tradeoff abstract SCENARIO -o OUT`: builds the triangular MDP by particle simulation and
// writes OUT/mdp.json (plus every exported model format, see exporters), then a summary. The
// files are staged and moved into OUT together (docs/reliability.md).
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "abstraction/mdp_builder.h"
#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "cli/pipeline.h"
#include "common/input_error.h"
#include "common/staged_directory.h"

namespace tradeoff::cli {
namespace {

int run_abstract(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string scenario_path, out_dir;
  AbstractionOptions ab;
  opts.add_options()
      ("scenario", po::value(&scenario_path)->required(), "scenario YAML file")
      ("output,o", po::value(&out_dir)->required(), "output directory OUT");
  add_abstraction_options(opts, ab);
  HeldOutOptions held;
  add_held_out_options(opts, held);
  po::positional_options_description pos;
  pos.add("scenario", 1);
  po::variables_map vm;
  if (!parse_options("abstract", "SCENARIO -o OUT [options]", opts, pos, args, vm)) return kOk;
  ab.seed_set = vm.count("seed") > 0;
  held.seed_set = vm.count("held-out-seed") > 0;
  if (held.seed_set && !held.enabled) throw InputError("command line", 0, "--held-out-seed", "needs --held-out");

  const Scenario sc = load_scenario(scenario_path);
  check_abstraction_memory(sc, ab);
  const std::uint64_t held_seed = held.enabled ? held_out_seed(held, ab.seed_set ? ab.seed : sc.seed) : 0;
  OutputGuard guard;
  guard.reads(scenario_path, "the scenario this command reads");
  guard.check_directory(out_dir, "-o", {"scenario.hash", "mdp.json", kHeldOutMdpFile, "model*"});
  // Staged and moved into OUT whole, under OUT's lock (common/staged_directory.h).
  StagedDirectory staged(out_dir);
  check_output_reuse(out_dir, sc, ab.force);
  write_scenario_stamp(staged.path(), sc);
  write_scenario_copy(staged.path(), scenario_path);
  staged.replace_output_set(mdp_derived_outputs());
  BuildStats stats;
  const TriangularMdp mdp = abstract_scenario(sc, ab, &stats);
  write_mdp_json(mdp, (std::filesystem::path(staged.path()) / "mdp.json").string());
  const Console console(ab.quiet);
  write_all_exports(mdp, sc, staged.path(), console);
  if (held.enabled)
    write_mdp_json(abstract_held_out(sc, ab, held_seed), (std::filesystem::path(staged.path()) / kHeldOutMdpFile).string());
  staged.commit();
  print_abstraction_summary(console.out(), sc, mdp, stats);
  if (held.enabled) console.out() << fmt::format("held-out      {} (seed {})\n", kHeldOutMdpFile, held_seed);
  abstraction_findings(sc, ab, mdp).print(console);
  console.result() << "wrote " << (std::filesystem::path(out_dir) / "mdp.json").string() << "\n";
  return kOk;
}

TRADEOFF_REGISTER_COMMAND("abstract", "build the triangular MDP of a scenario (OUT/mdp.json)", 10,
                          run_abstract);

}  // namespace
}  // namespace tradeoff::cli
