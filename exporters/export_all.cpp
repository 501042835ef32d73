#include "exporters/export_all.h"

#include <filesystem>
#include <sstream>

#include "abstraction/interval_mdp.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "exporters/explicit_writer.h"
#include "exporters/prism_model_writer.h"
#include "exporters/robust_model_writer.h"

namespace tradeoff::exporters {

ExportFormats ExportFormats::all() {
  ExportFormats f;
  f.prism = f.props = f.games = f.explicit_files = f.dot = f.robust = f.sched = true;
  f.dot_only_if_small = true;
  return f;
}

ExportFormats ExportFormats::parse(const std::string& list, const std::string& option) {
  ExportFormats f;
  std::stringstream ss(list);
  bool any = false;
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    any = true;
    if (item == "all") {
      const bool dot = f.dot;
      f = all();
      if (dot) f.dot_only_if_small = false;  // "all,dot": the drawing was asked for explicitly
    } else if (item == "prism") {
      f.prism = true;
    } else if (item == "props") {
      f.props = true;
    } else if (item == "games") {
      f.games = true;
    } else if (item == "explicit") {
      f.explicit_files = true;
    } else if (item == "dot") {
      f.dot = true;
      f.dot_only_if_small = false;
    } else if (item == "robust") {
      f.robust = true;
    } else if (item == "sched") {
      f.sched = true;
    } else {
      throw InputError("command line", 0, option,
                       "unknown format \"" + item +
                           "\" (expected prism, props, games, explicit, dot, robust, sched or all)");
    }
  }
  if (!any) throw InputError("command line", 0, option, "no format given (expected e.g. all or prism,props)");
  return f;
}

bool has_duration_objective(const std::vector<std::string>& objectives) {
  for (const std::string& o : objectives)
    if (o == "E_duration" || o == "duration") return true;
  return false;
}

bool scenario_has_duration_objective(const Scenario& scenario) {
  if (scenario.objectives.empty()) return scenario.model == RobotModel::linear2d;
  return has_duration_objective(scenario.objectives);
}

std::vector<std::string> write_schedule_files(const TriangularMdp& mdp, const std::vector<FixedSchedule>& schedules,
                                              const std::string& out_dir, const std::string& stem, bool selectable) {
  namespace fs = std::filesystem;
  const std::string model = (fs::path(out_dir) / (stem + ".prism")).string();
  const std::string props = (fs::path(out_dir) / (stem + ".props")).string();
  {
    AtomicFile f(model);
    write_schedule_model(mdp, schedules, f.stream(), selectable);
    f.commit();
  }
  {
    AtomicFile f(props);
    write_schedule_props(mdp, f.stream());
    f.commit();
  }
  return {model, props};
}

ExportResult export_all(const TriangularMdp& mdp, const std::string& out_dir,
                        const ExportFormats& formats, const ExportOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw EnvironmentError(out_dir, "cannot create the output directory", ec.value());
  const std::string problem = mdp.check();
  if (!problem.empty()) throw InputError(out_dir, 0, "", "refusing to export an inconsistent MDP: " + problem);

  ExportResult result;
  auto path = [&](const std::string& file) { return (fs::path(out_dir) / file).string(); };
  // Refuse the drawing before writing anything, so a failing command leaves no partial output.
  bool dot = formats.dot;
  if (dot && dot_too_large(mdp, options.dot)) {
    if (!formats.dot_only_if_small) write_dot(mdp, path("model.dot"), options.dot);  // throws
    dot = false;
    result.notes.push_back("model.dot not written: the MDP has " + std::to_string(mdp.state_count()) +
                           " states (more than " + std::to_string(options.dot.max_states) +
                           "); use 'tradeoff export --format dot --force' to draw it anyway");
  }
  if (formats.prism) {
    write_prism_model(mdp, path("model.prism"), PrismModelType::mdp);
    result.files.push_back(path("model.prism"));
  }
  if (formats.props) {
    write_prism_props(mdp, path("model.props"), options.properties);
    result.files.push_back(path("model.props"));
  }
  if (formats.games) {
    write_prism_model(mdp, path("model-games.prism"), PrismModelType::smg);
    write_games_props(mdp, path("model-games.props"), options.properties);
    result.files.push_back(path("model-games.prism"));
    result.files.push_back(path("model-games.props"));
  }
  if (formats.explicit_files)
    for (const std::string& f : write_explicit_files(mdp, path("model"))) result.files.push_back(f);
  if (dot) {
    write_dot(mdp, path("model.dot"), options.dot);
    result.files.push_back(path("model.dot"));
  }
  if (formats.robust) {
    // An MDP without counts or spread (explicit files, a version-1 mdp.json) has no intervals.
    if (const auto imdp = interval_mdp_if_possible(mdp, options.robust_beta)) {
      for (const std::string& f : write_robust_files(*imdp, {}, out_dir)) result.files.push_back(f);
    } else {
      result.notes.push_back("model-robust.prism not written: the MDP carries no counts or no reward spread "
                             "(abstract the scenario again)");
    }
  }
  if (formats.sched) {
    if (!options.schedules.empty()) {
      for (const std::string& f : write_schedule_files(mdp, options.schedules, out_dir)) result.files.push_back(f);
    } else {
      result.notes.push_back("model-sched.prism not written: no schedule to fix (sigma_on and sigma_off need the "
                             "triangular MDP of an abstraction)");
    }
  }
  return result;
}

}  // namespace tradeoff::exporters
