// `tradeoff compare OUT_A OUT_B [-o DIR] [--durations <=130,<=120,=90]`: compares two designs of
// the same mission (e.g. the hardware IPC vs IPC2) from their `tradeoff run` outputs: for each
// duration bound (given, or derived from the two fronts) which design reaches which P_targ /
// P_coll at what energy (exact LPs), where
// one dominates the other, and both fronts in one figure. Writes DIR/compare.md, compare.csv,
// DIR/figures/compare_fronts.{svg,png}, staged and moved into DIR together.
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "abstraction/mdp_json.h"
#include "cli/command.h"
#include "cli/console.h"
#include "cli/options.h"
#include "cli/output_paths.h"
#include "common/atomic_file.h"
#include "cli/pipeline.h"
#include "common/input_error.h"
#include "common/one_line_text.h"
#include "common/staged_directory.h"
#include "solver/objective.h"
#include "validation/design_comparison.h"
#include "validation/figures.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

std::string front_rows(const FrontFile& f) {
  std::string s = "# Pareto vertices of " + one_line_text(f.scenario_name) + ": vertex P_targ P_coll E_energy E_energy_loc E_duration\n";
  for (std::size_t v = 0; v < f.vertices.size(); ++v) {
    const ObjectiveValues& x = f.vertices[v];
    s += fmt::format("{} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g}\n", v + 1, x.p_targ, x.p_coll, x.energy_j,
                     x.energy_loc_j, x.duration_s);
  }
  return s;
}

int run_compare(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string dir_a, dir_b, out_dir, durations;
  bool no_figures = false, quiet = false;
  double max_memory_mb = 0;
  opts.add_options()
      ("a", po::value(&dir_a)->required(), "OUT_A (a `tradeoff run` output directory)")
      ("b", po::value(&dir_b)->required(), "OUT_B")
      ("output,o", po::value(&out_dir), "where to write (default: OUT_A/../compare)")
      ("durations", po::value(&durations),
       "duration bounds in s: <=D or =D, comma-separated, e.g. the paper's <=130,<=120,=90 (default: from the two "
       "fronts' vertices' E_duration: <= the longest, = the larger of the two fronts' shortest, and their midpoint; "
       "docs/outputs.md)")
      ("no-figures", po::bool_switch(&no_figures), "do not run gnuplot")
      ("quiet,q", po::bool_switch(&quiet), "only warnings, errors and what was written (docs/outputs.md)")
      ("max-memory", po::value(&max_memory_mb)->default_value(0),
       "refuse to read inputs needing more than this many MiB (0 = half of physical memory)");
  po::positional_options_description pos;
  pos.add("a", 1).add("b", 1);
  po::variables_map vm;
  if (!parse_options("compare", "OUT_A OUT_B [-o DIR] [--durations <=130,<=120,=90]", opts, pos, args, vm))
    return kOk;
  std::vector<DurationBound> bounds;
  if (vm.count("durations")) bounds = parse_duration_bounds(durations, "--durations");
  if (out_dir.empty()) out_dir = (fs::path(dir_a).lexically_normal().parent_path() / "compare").string();
  const std::size_t memory_cap = memory_cap_bytes(max_memory_mb);
  OutputGuard guard;
  for (const std::string& dir : {dir_a, dir_b}) {
    guard.reads((fs::path(dir) / "mdp.json").string(), "an MDP this command reads");
    guard.reads((fs::path(dir) / "pareto.json").string(), "a Pareto front this command reads");
  }
  guard.check_directory(out_dir, "-o", {"compare.md", "compare.csv", "figures/"});
  // DIR is locked and its files staged, then moved in together (docs/reliability.md).
  StagedDirectory staged(out_dir);

  auto load = [&](const std::string& dir) {
    const fs::path json = fs::path(dir) / "mdp.json";
    std::error_code ec;
    if (!fs::exists(json, ec)) throw InputError(json.string(), 0, "", "not found (run `tradeoff run` first)");
    return read_mdp_json(json.string(), memory_cap);
  };
  const TriangularMdp mdp_a = load(dir_a), mdp_b = load(dir_b);
  const FrontFile front_a = read_front_json((fs::path(dir_a) / "pareto.json").string(), memory_cap);
  const FrontFile front_b = read_front_json((fs::path(dir_b) / "pareto.json").string(), memory_cap);
  std::string bounds_origin;
  if (!vm.count("durations")) {
    bounds = default_duration_bounds(front_a, front_b);
    if (bounds.empty())
      throw InputError((fs::path(front_a.vertices.empty() ? dir_a : dir_b) / "pareto.json").string(), 0, "vertices",
                       "a front without vertices gives no duration bounds; give them with --durations");
    std::string list;
    for (const DurationBound& b : bounds) list += (list.empty() ? "" : ", ") + b.text();
    bounds_origin = "Duration bounds (no `--durations` given): " + list +
                    ", from the fronts' vertices: the longest E_duration of any vertex, the larger of the two "
                    "fronts' shortest, and between them, each rounded up to three significant digits.";
  }
  Comparison c = compare_designs(mdp_a, front_a, mdp_b, front_b, bounds);
  c.bounds_origin = bounds_origin;

  const fs::path out(staged.path());
  write_file_atomically((out / "compare.md").string(), comparison_markdown(c));
  {
    AtomicFile csv((out / "compare.csv").string());
    write_comparison_csv(c, csv.stream());
    csv.commit();
  }
  fs::create_directories(out / "figures");
  write_file_atomically((out / "figures" / "front_a.dat").string(), front_rows(front_a));
  write_file_atomically((out / "figures" / "front_b.dat").string(), front_rows(front_b));
  const Console console(quiet);
  console.out() << comparison_markdown(c);
  if (!no_figures) {
    std::vector<Objective> objs = front_a.objectives;
    for (const char* fmt : {"svg", "png"}) {
      // gnuplot runs in figures/ with relative names: DIR's path never reaches its parser.
      const fs::path fig = fs::absolute(out / "figures");
      const std::string made = std::string("compare_fronts.") + fmt;
      const GnuplotResult r = run_gnuplot(
          (fs::path(gnuplot_scripts_dir()) / "compare_fronts.gp").string(),
          {"fronta='front_a.dat'", "frontb='front_b.dat'", "namea=" + gnuplot_quote(c.name_a),
           "nameb=" + gnuplot_quote(c.name_b), "out=" + gnuplot_quote(made), std::string("fmt='") + fmt + "'",
           "cols=" + gnuplot_quote(front_columns(objs)), "names=" + gnuplot_quote(front_names(objs))},
          fig.string(), (fig / "gnuplot.log").string(), {made});
      if (!r.ok) {
        const std::string what = "figures/" + made + " not made: " + r.message;
        if (r.ran)
          Console::warning(what + " (log: " + one_line_text((fs::path(out_dir) / "figures" / "gnuplot.log").string()) + ")");
        else
          console.note(what);
        break;
      }
    }
  }
  staged.commit();
  console.result() << "wrote " << (fs::path(out_dir) / "compare.md").string() << "\n";
  return kOk;
}

TRADEOFF_REGISTER_COMMAND("compare", "compare two designs' fronts under duration bounds (compare.md)", 70,
                          run_compare);

}  // namespace
}  // namespace tradeoff::cli
