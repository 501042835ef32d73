#include "validation/figures.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "common/atomic_file.h"
#include "common/one_line_text.h"
#include "common/worker_threads.h"
#include "solver/prediction_error.h"

extern char** environ;

namespace tradeoff {
namespace {

namespace fs = std::filesystem;

int column_of(Objective o) {
  switch (o) {
    case Objective::p_targ: return 2;
    case Objective::p_coll: return 3;
    case Objective::e_energy: return 4;
    case Objective::e_energy_loc: return 5;
    case Objective::e_duration: return 6;
  }
  return 2;
}

// The objectives in the data files' column order (column 2 first).
constexpr Objective kColumnOrder[] = {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_energy_loc,
                                      Objective::e_duration};

std::string number_or_nan(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "NaN"; }

std::string values_row(const std::string& label, const ObjectiveValues& v, const ObjectiveValues& se) {
  std::string row = label;
  for (Objective o : kColumnOrder) row += " " + number_or_nan(v.get(o));
  for (Objective o : kColumnOrder) {
    const PredictionInterval iv = prediction_interval(o, v.get(o), se.get(o));
    row += " " + number_or_nan(iv.low) + " " + number_or_nan(iv.high);
  }
  return row + "\n";
}

// The last line gnuplot wrote that says something (its error comes last), made one line.
std::string last_log_line(const std::string& log_path) {
  std::ifstream in(log_path, std::ios::binary);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r^") != std::string::npos) last = line;
  const auto b = last.find_first_not_of(" \t");
  last = b == std::string::npos ? "" : last.substr(b);
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return one_line_text(last);
}

// gnuplot only warns when a data file cannot be opened, and draws the figure without it: the
// first such warning, made one line, or "" if there is none.
std::string unreadable_file_warning(const std::string& log_path) {
  std::ifstream in(log_path, std::ios::binary);
  for (std::string line; std::getline(in, line);)
    if (line.find("Cannot find or open file") != std::string::npos)
      return one_line_text(line.size() > 300 ? line.substr(0, 300) + "..." : line);
  return "";
}

void write_polygon(std::string& s, const Polygon& poly) {
  for (const Point2& p : poly) s += fmt::format("{:.6g} {:.6g}\n", p.x_m, p.y_m);
  if (!poly.empty()) s += fmt::format("{:.6g} {:.6g}\n", poly.front().x_m, poly.front().y_m);
  s += "\n";
}

}  // namespace

std::string gnuplot_scripts_dir() {
  if (const char* env = std::getenv("TRADEOFF_SCRIPTS_DIR"); env && *env) return env;
  return TRADEOFF_DEFAULT_SCRIPTS_DIR;
}

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((fs::path(dir) / "gnuplot").c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

std::string gnuplot_quote(const std::string& s) {
  // A control character (a newline from a scenario name) would end gnuplot's command: escaped.
  std::string out = "'";
  for (char c : one_line_text(s)) {
    if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

bool figure_file_complete(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".png") {
    static const std::string signature("\x89PNG\r\n\x1a\n", 8);
    // The last chunk: length 0, type IEND, its CRC.
    static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
    return bytes.size() >= signature.size() + iend.size() && bytes.compare(0, signature.size(), signature) == 0 &&
           bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
  }
  if (ext == ".svg") {
    const std::size_t end = bytes.find_last_not_of(" \t\r\n");
    return bytes.find("<svg") != std::string::npos && end != std::string::npos && end >= 5 &&
           bytes.compare(end - 5, 6, "</svg>") == 0;
  }
  return !bytes.empty();
}

GnuplotResult run_gnuplot(const std::string& script, const std::vector<std::string>& assignments,
                          const std::string& working_dir, const std::string& log_path,
                          const std::vector<std::string>& outputs) {
  GnuplotResult res;
  const std::string script_name = one_line_text(fs::path(script).filename().string());
  if (!gnuplot_available()) {
    res.message = "gnuplot not found in PATH; figures skipped (the data files are written)";
    return res;
  }
  std::string statements;
  for (const std::string& a : assignments) statements += a + "; ";
  // An argument vector, not a command line: the script's path needs no quoting.
  const std::string script_abs = fs::absolute(script).string();
  std::vector<std::string> argv = {"gnuplot", "-e", statements, script_abs};
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);

  std::error_code ec;
  for (const std::string& o : outputs) fs::remove(fs::path(working_dir) / o, ec);  // no stale figure passes
  const std::string log_abs = fs::absolute(log_path).string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_abs.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  // The child changes into the working directory before exec (glibc >= 2.29).
  posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    res.message = "could not start gnuplot for " + script_name + ": " + std::strerror(rc);
    return res;
  }
  res.ran = true;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    res.message = "gnuplot failed on " + script_name +
                  (WIFEXITED(status) ? fmt::format(" (exit status {})", WEXITSTATUS(status))
                                     : fmt::format(" (signal {})", WIFSIGNALED(status) ? WTERMSIG(status) : 0)) +
                  ": " + last_log_line(log_abs);
  } else if (const std::string warning = unreadable_file_warning(log_abs); !warning.empty()) {
    res.message = "gnuplot could not read a data file of " + script_name + ": " + warning;
  } else {
    for (const std::string& o : outputs)
      if (!figure_file_complete((fs::path(working_dir) / o).string())) {
        res.message = "gnuplot did not write " + one_line_text(o) + " whole (" + script_name + ")";
        break;
      }
    res.ok = res.message.empty();
  }
  if (!res.ok)
    for (const std::string& o : outputs) fs::remove(fs::path(working_dir) / o, ec);  // no half-made figure
  return res;
}

void write_workspace_data(const Scenario& sc, const std::string& dir) {
  fs::create_directories(dir);
  std::string obstacles = "# obstacle polygons (closed), one block each: x_m y_m\n";
  for (const Polygon& p : sc.workspace.obstacles) write_polygon(obstacles, p);
  if (sc.workspace.obstacles.empty()) obstacles += "NaN NaN\n";
  std::string target = "# target polygon (closed): x_m y_m\n";
  write_polygon(target, sc.workspace.target);
  std::string waypoints = "# initial position x~_0 then waypoints x~_1..x~_n: x_m y_m index\n";
  waypoints += fmt::format("{:.6g} {:.6g} 0\n", sc.initial_state.at(0), sc.initial_state.at(1));
  for (std::size_t k = 0; k < sc.waypoints.size(); ++k)
    waypoints += fmt::format("{:.6g} {:.6g} {}\n", sc.waypoints[k].x_m, sc.waypoints[k].y_m, k + 1);
  write_file_atomically((fs::path(dir) / "obstacles.dat").string(), obstacles);
  write_file_atomically((fs::path(dir) / "target.dat").string(), target);
  write_file_atomically((fs::path(dir) / "waypoints.dat").string(), waypoints);
}

void write_front_data(const ParetoReport& report, const std::string& dir, const std::string& stem) {
  fs::create_directories(dir);
  std::string columns;
  for (Objective o : kColumnOrder) columns += std::string(" ") + objective_name(o);
  for (Objective o : kColumnOrder)
    columns += fmt::format(" {0}_ci95_low {0}_ci95_high", objective_name(o));
  const std::string intervals_note =
      "# the intervals: the prediction +- 1.96 standard errors, clipped to the objective's range "
      "(docs/uncertainty.md); NaN where the standard error is unknown\n";
  std::string front = "# Pareto vertices: vertex" + columns + "\n" + intervals_note;
  for (std::size_t v = 0; v < report.front.vertices.size(); ++v)
    front += values_row(std::to_string(v + 1), report.front.vertices[v].values, report.front.vertices[v].standard_error);
  std::string refs = "# reference schedules: name" + columns + "\n" + intervals_note;
  const ObjectiveValues unknown = ObjectiveValues::unknown();
  refs += report.sigma_on ? values_row("sigma_on", report.sigma_on->values, report.sigma_on->standard_error)
                          : values_row("sigma_on", unknown, unknown);
  refs += report.sigma_off ? values_row("sigma_off", report.sigma_off->values, report.sigma_off->standard_error)
                           : values_row("sigma_off", unknown, unknown);
  write_file_atomically((fs::path(dir) / (stem + ".dat")).string(), front);
  write_file_atomically((fs::path(dir) / (stem + "_references.dat")).string(), refs);
}

std::string front_columns(const std::vector<Objective>& objectives) {
  std::string s;
  for (Objective o : objectives) s += (s.empty() ? "" : " ") + std::to_string(column_of(o));
  return s;
}

std::string front_names(const std::vector<Objective>& objectives) {
  std::string s;
  for (Objective o : objectives) s += (s.empty() ? "" : " ") + std::string(objective_name(o));
  return s;
}

}  // namespace tradeoff

#include "validation/monte_carlo.h"
#include "validation/validation_files.h"

namespace tradeoff {

void write_run_figure_data(const Scenario& sc, const ParetoReport& report,
                           const std::vector<ValidationResult>& results, const std::string& dir) {
  write_workspace_data(sc, dir);
  write_front_data(report, dir);
  for (const ValidationResult& r : results) {
    AtomicFile f((fs::path(dir) / ("collisions_" + r.name + ".dat")).string());
    write_collision_data(r, f.stream());
    f.commit();
  }
}

// The modules' names for the workspace figure's key, separated by spaces (gnuplot's word()).
std::string module_words(const Scenario& sc) {
  std::string words;
  for (const std::string& name : sc.mdp_module_names()) words += (words.empty() ? "" : " ") + name;
  return words;
}

FigureSet make_run_figures(const Scenario& sc, const ParetoReport& report,
                           const std::vector<ValidationResult>& results, const std::string& out_dir,
                           const std::string& shown_out_dir) {
  FigureSet set;
  const fs::path out = fs::absolute(out_dir);
  const fs::path fig = out / "figures";
  fs::create_directories(fig);
  write_run_figure_data(sc, report, results, fig.string());
  const std::string scripts = gnuplot_scripts_dir();
  if (!gnuplot_available()) {
    set.notes.push_back("gnuplot not found in PATH: figures skipped (data files are in figures/)");
    return set;
  }
  // One gnuplot process per figure and format. They are independent, so they run side by side;
  // each writes its own log, and the logs are joined into figures/gnuplot.log in job order.
  // gnuplot runs in figures/ and is given relative names only: OUT's path never reaches its parser.
  struct Job {
    std::string script;
    std::vector<std::string> vars;
    std::vector<std::string> made;  // figure files, relative to figures/
    std::string format;
    GnuplotResult result;
  };
  std::vector<Job> jobs;
  auto add = [&](const std::string& script, const std::vector<std::string>& vars, const std::vector<std::string>& made) {
    for (const char* format : {"svg", "png"}) {
      Job job{script, vars, {}, format, {}};
      job.vars.push_back(std::string("fmt='") + format + "'");
      for (std::string& a : job.vars) {
        const auto pos = a.find("@EXT@");
        if (pos != std::string::npos) a.replace(pos, 5, format);
      }
      for (const std::string& m : made) job.made.push_back(m + "." + format);
      jobs.push_back(std::move(job));
    }
  };
  const Workspace& w = sc.workspace;
  for (const ValidationResult& r : results) {
    const std::string base = "workspace_" + r.name;
    std::size_t collided = 0;
    for (std::size_t k = 0; k < r.trajectories.size() && k < r.trajectory_collided.size(); ++k)
      collided += r.trajectory_collided[k] ? 1 : 0;
    add("workspace.gp",
        {"runs=" + gnuplot_quote("../trajectories/" + r.name + ".dat"),
         "collisions=" + gnuplot_quote("collisions_" + r.name + ".dat"), fmt::format("ncoll={}", collided),
         "colltitle=" + gnuplot_quote(fmt::format("collision ({} of {} runs)", collided, r.trajectories.size())),
         "out=" + gnuplot_quote(base + ".@EXT@"),
         "title=" + gnuplot_quote(fmt::format("{}: {} closed-loop runs under {}", sc.name, r.trajectories.size(), r.name)),
         fmt::format("xmin={}; xmax={}; ymin={}; ymax={}", w.x_min_m, w.x_max_m, w.y_min_m, w.y_max_m),
         fmt::format("modules={}", std::max(1, sc.module_count())),
         "modnames=" + gnuplot_quote(module_words(sc))},
        {base});
  }
  // pareto_front.gp draws the 3-D figure only for three objectives or more.
  std::vector<std::string> pareto_made;
  if (report.front.objectives.size() >= 3) pareto_made.push_back("pareto_3d");
  pareto_made.push_back("pareto_projections");
  add("pareto_front.gp",
      {"front='front.dat'", "refs='front_references.dat'", "out='pareto'",
       "cols=" + gnuplot_quote(front_columns(report.front.objectives)),
       "names=" + gnuplot_quote(front_names(report.front.objectives)), "title=" + gnuplot_quote(sc.name)},
      pareto_made);

  auto part_log = [&](std::size_t k) { return (fig / fmt::format("gnuplot.log.part{}", k)).string(); };
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t k; (k = next.fetch_add(1)) < jobs.size();)
      jobs[k].result =
          run_gnuplot((fs::path(scripts) / jobs[k].script).string(), jobs[k].vars, fig.string(), part_log(k), jobs[k].made);
  };
  const unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  run_worker_threads(
      threads, [&](unsigned) { worker(); }, [&] { next = jobs.size(); });

  const std::string log = (fig / "gnuplot.log").string();
  const std::string shown_log =
      one_line_text((fs::path(shown_out_dir.empty() ? out_dir : shown_out_dir) / "figures" / "gnuplot.log").string());
  std::string joined;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& job = jobs[k];
    joined += fmt::format("# {} ({})\n", job.script, job.format);
    std::ifstream in(part_log(k), std::ios::binary);
    joined.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::error_code ec;
    fs::remove(part_log(k), ec);
    if (!job.result.ok) {
      std::string names;
      for (const std::string& m : job.made) {
        names += (names.empty() ? "figures/" : ", figures/") + m;
        set.missing.push_back("figures/" + m);
      }
      (job.result.ran ? set.warnings : set.notes)
          .push_back(job.result.ran ? names + " not made: " + job.result.message + " (log: " + shown_log + ")"
                                    : names + " not made: " + job.result.message);
      continue;
    }
    for (const std::string& m : job.made) set.files.push_back("figures/" + m);
  }
  write_file_atomically(log, joined);
  return set;
}

}  // namespace tradeoff
