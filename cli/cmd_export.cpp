// `tradeoff export SCENARIO|OUT -o OUT2 [--format ...]`: writes the MDP as PRISM / PRISM-games
// models and properties, PRISM explicit files and a DOT drawing (docs/exporters.md). The input
// is a scenario (abstracted first), an output directory holding mdp.json, an mdp.json file, or
// PRISM explicit files (.tra).
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <optional>
#include <sstream>

#include "abstraction/mdp_json.h"
#include "abstraction/scenario_loader.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "cli/pipeline.h"
#include "common/input_error.h"
#include "common/staged_directory.h"
#include "exporters/explicit_reader.h"
#include "exporters/export_all.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

int run_export(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string input, out_dir, formats = "all", objectives;
  AbstractionOptions ab;
  opts.add_options()
      ("input", po::value(&input)->required(), "SCENARIO (.yaml), OUT directory or mdp.json, or a .tra file")
      ("output,o", po::value(&out_dir)->required(), "output directory")
      ("format", po::value(&formats)->default_value("all"),
       "comma-separated: prism, props, games, explicit, dot, robust, sched, or all")
      ("objectives", po::value(&objectives),
       "objectives for the property files, e.g. E_energy,P_targ,P_coll,E_duration (default: the "
       "scenario's; without a scenario, no E_duration)");
  add_abstraction_options(opts, ab);
  po::positional_options_description pos;
  pos.add("input", 1);
  po::variables_map vm;
  if (!parse_options("export", "SCENARIO|OUT -o OUT2 [--format LIST] [options]\n\n"
                     "  --force also draws model.dot for models above the size limit.",
                     opts, pos, args, vm))
    return kOk;
  ab.seed_set = vm.count("seed") > 0;
  const exporters::ExportFormats selected = exporters::ExportFormats::parse(formats);

  TriangularMdp mdp;
  const std::vector<std::string> objective_names = split_list(objectives);
  bool duration = exporters::has_duration_objective(objective_names);
  std::error_code ec;
  std::optional<StagedDirectory> staged;  // OUT2, locked, written whole (docs/reliability.md)
  Findings found;
  OutputGuard guard;
  const std::vector<std::string> writes = {"scenario.hash", "model*"};
  if (ends_with(input, ".yaml") || ends_with(input, ".yml")) {
    const Scenario sc = load_scenario(input);
    check_abstraction_memory(sc, ab);
    guard.reads(input, "the scenario this command reads");
    guard.check_directory(out_dir, "-o", writes);
    staged.emplace(out_dir);
    check_output_reuse(out_dir, sc, ab.force);
    write_scenario_stamp(staged->path(), sc);
    BuildStats stats;
    mdp = abstract_scenario(sc, ab, &stats);
    found = abstraction_findings(sc, ab, mdp);
    if (!vm.count("objectives")) duration = exporters::scenario_has_duration_objective(sc);
  } else if (ends_with(input, ".tra")) {
    const std::string prefix = input.substr(0, input.size() - 4);
    guard.reads(input, "the explicit model this command reads");
    guard.reads(prefix + ".lab", "the labels of the explicit model this command reads");
    guard.check_directory(out_dir, "-o", writes);
    OutputGuard::check_same_mdp(out_dir, "-o", input, "its models");
    staged.emplace(out_dir);
    mdp = exporters::read_explicit_model(input, nullptr, ab.max_memory_bytes());
  } else {
    std::string json = input;
    if (fs::is_directory(input, ec)) json = (fs::path(input) / "mdp.json").string();
    if (!fs::exists(json, ec))
      throw InputError(json, 0, "", fs::is_directory(input, ec)
                                        ? "no mdp.json in this directory (run 'tradeoff abstract' first)"
                                        : "no such file: expected a scenario (.yaml), an output directory, "
                                          "an mdp.json or a .tra file");
    guard.reads(json, "the MDP this command reads");
    guard.check_directory(out_dir, "-o", writes);
    OutputGuard::check_same_mdp(out_dir, "-o", json, "its models");
    staged.emplace(out_dir);
    mdp = read_mdp_json(json, ab.max_memory_bytes());
  }

  exporters::ExportOptions options;
  options.properties.duration_objective = duration;
  options.dot.force = ab.force;
  options.schedules = reference_fixed_schedules(mdp);  // model-sched.prism: sigma_on, sigma_off
  const exporters::ExportResult r = exporters::export_all(mdp, staged->path(), selected, options);
  staged->commit();
  const Console console(ab.quiet);
  found.print(console);
  for (const std::string& f : r.files) console.result() << "wrote " << staged->final_path_of(f) << "\n";
  for (const std::string& n : r.notes) console.note(n);
  return kOk;
}

TRADEOFF_REGISTER_COMMAND("export", "write the MDP as PRISM/PRISM-games models, explicit files, DOT", 20,
                          run_export);

}  // namespace
}  // namespace tradeoff::cli
