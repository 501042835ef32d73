#include "sweep/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <map>

#include "common/atomic_file.h"
#include "common/one_line_text.h"
#include "validation/design_comparison.h"
#include "validation/figures.h"

namespace tradeoff::sweep {
namespace {

namespace fs = std::filesystem;

// A lines-per-figure limit that keeps a legend readable.
constexpr std::size_t kMaxSeries = 12;
constexpr std::size_t kMaxFronts = 10;

std::string file_stem(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

std::string terminal_lines(int w, int h) {
  return fmt::format(
      "if (fmt eq 'png') {{ set terminal pngcairo size {0},{1} font ',10' }} else {{ set terminal svg size {0},{1} font 'sans,10' }}\n"
      "set output out\n"
      // Field paths are full of underscores, which gnuplot's enhanced text would take as subscripts.
      "set termoption noenhanced\n",
      w, h);
}

// Runs `script` for both formats; records the figures or why they are missing. gnuplot runs in
// `dir` and the scripts name their data files relatively: OUT's path never reaches its parser.
// A failed format's log stays beside the figures; the note names it where it will be, below
// `shown_dir` (OUT/figures once the staged files are moved in).
void render(const std::string& dir, const std::string& shown_dir, const std::string& stem, SweepFigures& figs) {
  for (const char* ext : {"svg", "png"}) {
    const std::string made = stem + "." + ext, log = made + ".log";
    const GnuplotResult r = run_gnuplot((fs::path(dir) / (stem + ".gp")).string(),
                                        {fmt::format("fmt='{}'", ext), "out=" + gnuplot_quote(made)}, dir,
                                        (fs::path(dir) / log).string(), {made});
    if (r.ok) {
      figs.files.push_back("figures/" + made);
      std::error_code ec;
      fs::remove(fs::path(dir) / log, ec);
    } else {
      figs.notes.push_back("figures/" + made + " not made: " + r.message +
                           (r.ran ? " (log: " + one_line_text((fs::path(shown_dir) / log).string()) + ")" : ""));
      if (!r.ran) return;
    }
  }
}

// A parameter by its last path component (boot_time_s), which is what fits in a legend.
std::string short_name(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

// The series a design belongs to in the figure over `axis`: its values of the other parameters.
std::string series_name(const SweepPlan& plan, const Design& d, std::size_t axis) {
  std::string name;
  for (std::size_t p = 0; p < plan.parameter_names.size(); ++p)
    if (p != axis) name += (name.empty() ? "" : ", ") + short_name(plan.parameter_names[p]) + " = " + d.parameters[p];
  return name;
}

void energy_by_axis(const SweepSummary& s, std::size_t axis, const std::string& dir, const std::string& out_dir,
                    SweepFigures& figs) {
  const SweepPlan& plan = *s.plan;
  const bool numeric = plan.parameter_numeric[axis];
  // The axis's values in plan order (its x positions), and one series per combination of the rest.
  std::vector<std::string> xs;
  std::map<std::string, std::size_t> x_of;
  std::vector<std::string> series_names;
  std::map<std::string, std::size_t> series_of;
  for (const SweepRow& row : s.rows) {
    const std::string& x = row.design->parameters[axis];
    if (x_of.emplace(x, xs.size()).second) xs.push_back(x);
    const std::string name = series_name(plan, *row.design, axis);
    if (series_of.emplace(name, series_names.size()).second) series_names.push_back(name);
  }
  if (xs.size() < 2) return;
  const std::size_t shown = std::min(series_names.size(), kMaxSeries);
  std::vector<std::vector<double>> y(series_names.size(), std::vector<double>(xs.size(), std::nan("")));
  for (const SweepRow& row : s.rows) {
    if (!row.result || !row.result->answers.feasible) continue;
    const std::string name = series_name(plan, *row.design, axis);
    y[series_of.at(name)][x_of.at(row.design->parameters[axis])] = row.result->answers.cheapest.energy_j;
  }
  bool any = false;
  for (std::size_t k = 0; k < shown; ++k)
    for (double v : y[k]) any = any || std::isfinite(v);
  if (!any) return;  // no design meets the requirements: nothing to draw (gnuplot would fail)
  std::string stem = "energy_by_" + file_stem(plan.parameter_names[axis]);
  // Two parameters that differ only in punctuation would share a file name.
  for (std::size_t other = 0; other < axis; ++other)
    if (file_stem(plan.parameter_names[other]) == file_stem(plan.parameter_names[axis])) stem += "_" + std::to_string(axis + 1);
  std::string data = fmt::format("# min E_energy (J) meeting the requirements against {}; one block per series\n",
                                 plan.parameter_names[axis]);
  for (std::size_t k = 0; k < shown; ++k) {
    data += "# " + series_names[k] + "\n";
    for (std::size_t i = 0; i < xs.size(); ++i)
      data += fmt::format("{} {}\n", numeric ? xs[i] : std::to_string(i), std::isfinite(y[k][i]) ? fmt::format("{}", y[k][i]) : "NaN");
    data += "\n\n";
  }
  write_file_atomically((fs::path(dir) / (stem + ".dat")).string(), data);
  std::string gp = terminal_lines(900, 600);
  gp += fmt::format("set title {}\n", gnuplot_quote(fmt::format(
                                           "{}: minimum expected energy meeting {}{}", plan.name,
                                           plan.requirements_text.empty() ? "no requirement" : plan.requirements_text,
                                           series_names.size() > shown ? fmt::format(" (first {} of {} lines)", shown, series_names.size()) : "")));
  gp += fmt::format("set xlabel {}\nset ylabel 'min E_energy (J)'\nset key below\nset grid\n",
                    gnuplot_quote(plan.parameter_names[axis]));
  if (!numeric) {
    std::string tics;
    for (std::size_t i = 0; i < xs.size(); ++i) tics += fmt::format("{}{} {}", i ? ", " : "", gnuplot_quote(xs[i]), i);
    gp += "set xtics (" + tics + ")\nset xrange [-0.5:" + std::to_string(xs.size()) + "-0.5]\n";
  } else {
    gp += "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";
  }
  std::string plot = "plot ";
  for (std::size_t k = 0; k < shown; ++k)
    plot += fmt::format("{}'{}.dat' index {} using 1:2 with linespoints title {}", k ? ", \\\n     " : "", stem, k,
                        gnuplot_quote(series_names[k].empty() ? "designs" : series_names[k]));
  gp += plot + "\n";
  write_file_atomically((fs::path(dir) / (stem + ".gp")).string(), gp);
  render(dir, (fs::path(out_dir) / "figures").string(), stem, figs);
}

void fronts_overlaid(const SweepSummary& s, const std::string& dir, const std::string& out_dir, std::size_t max_memory,
                     SweepFigures& figs) {
  if (s.ranking.empty()) return;
  std::string data = "# E_energy / P_targ trade-off of the cheapest designs (the front's vertices no other beats in both): E_energy_J P_targ P_coll; one block per design\n";
  std::vector<std::string> names;
  for (std::size_t i : s.ranking) {
    if (names.size() == kMaxFronts) break;
    const Design& d = *s.rows[i].design;
    const FrontFile f = read_front_json((fs::path(out_dir) / "designs" / d.id / "pareto.json").string(), max_memory);
    // The front projected on (E_energy, P_targ) holds points another beats in both; only the
    // trade-off curve is drawn: the vertices no other vertex of the design beats in these two.
    std::vector<ObjectiveValues> v = f.vertices;
    std::sort(v.begin(), v.end(), [](const ObjectiveValues& a, const ObjectiveValues& b) {
      return a.energy_j != b.energy_j ? a.energy_j < b.energy_j : a.p_targ > b.p_targ;
    });
    data += "# " + d.id + "\n";
    double best_p = -1.0;
    for (const ObjectiveValues& x : v)
      if (x.p_targ > best_p) {
        best_p = x.p_targ;
        data += fmt::format("{} {} {}\n", x.energy_j, x.p_targ, x.p_coll);
      }
    data += "\n\n";
    names.push_back(d.id);
  }
  write_file_atomically((fs::path(dir) / "fronts.dat").string(), data);
  std::string gp = terminal_lines(900, 600);
  gp += fmt::format("set title {}\n", gnuplot_quote(fmt::format("{}: E_energy against P_targ on the fronts of the {} cheapest designs meeting the requirements",
                                                              s.plan->name, names.size())));
  gp += "set xlabel 'E_energy (J)'\nset ylabel 'P_targ'\nset key below\nset grid\nplot ";
  for (std::size_t k = 0; k < names.size(); ++k)
    gp += fmt::format("{}'fronts.dat' index {} using 1:2 with linespoints pt {} ps 0.7 title {}", k ? ", \\\n     " : "", k,
                      k + 1, gnuplot_quote(names[k]));
  gp += "\n";
  write_file_atomically((fs::path(dir) / "fronts.gp").string(), gp);
  render(dir, (fs::path(out_dir) / "figures").string(), "fronts", figs);
}

}  // namespace

SweepFigures make_sweep_figures(const SweepSummary& s, const std::string& dir, const std::string& out_dir,
                                std::size_t max_memory_bytes) {
  SweepFigures figs;
  fs::create_directories(dir);
  if (!gnuplot_available()) figs.notes.push_back("gnuplot not found in PATH: figures skipped (data files are in figures/)");
  for (std::size_t a = 0; a < s.plan->parameter_names.size(); ++a) energy_by_axis(s, a, dir, out_dir, figs);
  fronts_overlaid(s, dir, out_dir, max_memory_bytes, figs);
  return figs;
}

}  // namespace tradeoff::sweep
