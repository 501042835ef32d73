#include "validation/figures.h"

#include <algorithm>
#include <atomic>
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

std::string values_row(const std::string& label, const ObjectiveValues& v) {
  return fmt::format("{} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g}\n", label, v.p_targ, v.p_coll, v.energy_j,
                     v.energy_loc_j, v.duration_s);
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

GnuplotResult run_gnuplot(const std::string& script, const std::vector<std::string>& assignments,
                          const std::string& working_dir, const std::string& log_path) {
  GnuplotResult res;
  if (!gnuplot_available()) {
    res.message = "gnuplot not found in PATH; figures skipped (the data files are written)";
    return res;
  }
  std::string statements;
  for (const std::string& a : assignments) statements += a + "; ";
  const std::string script_abs = fs::absolute(script).string();
  std::vector<std::string> argv = {"gnuplot", "-e", statements, script_abs};
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, fs::absolute(log_path).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  // The child changes into the working directory before exec (glibc >= 2.29).
  posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    res.message = "could not start gnuplot";
    return res;
  }
  res.ran = true;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  res.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!res.ok) res.message = "gnuplot failed on " + script + " (log: " + log_path + ")";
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
  std::string front = "# Pareto vertices: vertex P_targ P_coll E_energy E_energy_loc E_duration\n";
  for (std::size_t v = 0; v < report.front.vertices.size(); ++v)
    front += values_row(std::to_string(v + 1), report.front.vertices[v].values);
  std::string refs = "# reference schedules: name P_targ P_coll E_energy E_energy_loc E_duration\n";
  const std::string nan_row = "{} NaN NaN NaN NaN NaN\n";
  refs += report.sigma_on ? values_row("sigma_on", report.sigma_on->values) : fmt::format(fmt::runtime(nan_row), "sigma_on");
  refs += report.sigma_off ? values_row("sigma_off", report.sigma_off->values)
                           : fmt::format(fmt::runtime(nan_row), "sigma_off");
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

namespace tradeoff {

FigureSet make_run_figures(const Scenario& sc, const ParetoReport& report,
                           const std::vector<ValidationResult>& results, const std::string& out_dir) {
  FigureSet set;
  const fs::path out = fs::absolute(out_dir);
  const fs::path fig = out / "figures";
  fs::create_directories(fig);
  write_workspace_data(sc, fig.string());
  write_front_data(report, fig.string());
  const std::string scripts = gnuplot_scripts_dir();
  if (!gnuplot_available()) {
    set.notes.push_back("gnuplot not found in PATH: figures skipped (data files are in figures/)");
    return set;
  }
  // One gnuplot process per figure and format. They are independent, so they run side by side;
  // each writes its own log, and the logs are joined into figures/gnuplot.log in job order.
  struct Job {
    std::string script;
    std::vector<std::string> vars;
    std::vector<std::string> made;
    std::string format;
    GnuplotResult result;
  };
  std::vector<Job> jobs;
  auto add = [&](const std::string& script, const std::vector<std::string>& vars, const std::vector<std::string>& made) {
    for (const char* format : {"svg", "png"}) {
      Job job{script, vars, made, format, {}};
      job.vars.push_back(std::string("fmt='") + format + "'");
      for (std::string& a : job.vars) {
        const auto pos = a.find("@EXT@");
        if (pos != std::string::npos) a.replace(pos, 5, format);
      }
      jobs.push_back(std::move(job));
    }
  };
  const Workspace& w = sc.workspace;
  for (const ValidationResult& r : results) {
    const std::string base = "workspace_" + r.name;
    add("workspace.gp",
        {"datadir=" + gnuplot_quote(fig.string()), "runs=" + gnuplot_quote((out / "trajectories" / (r.name + ".dat")).string()),
         "out=" + gnuplot_quote(base + ".@EXT@"),
         "title=" + gnuplot_quote(fmt::format("{}: {} closed-loop runs under {}", sc.name, r.trajectories.size(), r.name)),
         fmt::format("xmin={}; xmax={}; ymin={}; ymax={}", w.x_min_m, w.x_max_m, w.y_min_m, w.y_max_m)},
        {base});
  }
  add("pareto_front.gp",
      {"front=" + gnuplot_quote((fig / "front.dat").string()),
       "refs=" + gnuplot_quote((fig / "front_references.dat").string()), "out='pareto'",
       "cols=" + gnuplot_quote(front_columns(report.front.objectives)),
       "names=" + gnuplot_quote(front_names(report.front.objectives)), "title=" + gnuplot_quote(sc.name)},
      {"pareto_3d", "pareto_projections"});

  auto part_log = [&](std::size_t k) { return (fig / fmt::format("gnuplot.log.part{}", k)).string(); };
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t k; (k = next.fetch_add(1)) < jobs.size();)
      jobs[k].result = run_gnuplot((fs::path(scripts) / jobs[k].script).string(), jobs[k].vars, fig.string(), part_log(k));
  };
  const unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  run_worker_threads(
      threads, [&](unsigned) { worker(); }, [&] { next = jobs.size(); });

  const std::string log = (fig / "gnuplot.log").string();
  std::string joined;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& job = jobs[k];
    joined += fmt::format("# {} ({})\n", job.script, job.format);
    std::ifstream in(part_log(k), std::ios::binary);
    joined.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::error_code ec;
    fs::remove(part_log(k), ec);
    if (!job.result.ok) {
      set.notes.push_back(job.result.ran ? "gnuplot failed on " + job.script + " (log: " + log + ")" : job.result.message);
      continue;
    }
    for (const std::string& m : job.made) set.files.push_back("figures/" + m + "." + job.format);
  }
  write_file_atomically(log, joined);
  return set;
}

}  // namespace tradeoff
