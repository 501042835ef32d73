#include "validation/validation_files.h"

#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <ostream>

#include "common/one_line_text.h"
#include "solver/pareto_report.h"
#include "solver/prediction_error.h"

namespace tradeoff {
namespace {

using ordered_json = nlohmann::ordered_json;

// NaN (an unknown standard error) is written as null.
ordered_json keyed(const std::function<double(Objective)>& f) {
  ordered_json j = ordered_json::object();
  for (Objective o : all_objectives()) {
    const double v = f(o);
    j[objective_name(o)] = std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
  }
  return j;
}


bool is_probability(Objective o) { return o == Objective::p_targ || o == Objective::p_coll; }

// The verdicts over all schedules, as validation.json and the last line count them.
struct VerdictCounts {
  std::size_t values = 0, inconsistent = 0, outside = 0;
  std::size_t held_out_values = 0, held_out_inconsistent = 0;
};

VerdictCounts count_verdicts(const std::vector<ValidationResult>& results) {
  VerdictCounts c;
  for (const ValidationResult& r : results) {
    c.values += all_objectives().size();
    c.inconsistent += r.inconsistent().size();
    c.outside += r.outside_interval().size();
    if (r.held_out) {
      c.held_out_values += all_objectives().size();
      c.held_out_inconsistent += r.held_out_inconsistent().size();
    }
  }
  return c;
}

}  // namespace

std::string format_objective(Objective o, double v) {
  if (std::abs(v) < 5e-13) v = 0.0;  // no "-0.0"
  return is_probability(o) ? fmt::format("{:.4f}", v) : fmt::format("{:.1f}", v);
}

std::string format_standard_error(Objective o, double se) {
  if (!std::isfinite(se)) return "-";
  return is_probability(o) ? fmt::format("{:.4f}", se) : fmt::format("{:.2f}", se);
}

std::string verdict_line(const std::vector<ValidationResult>& results) {
  const VerdictCounts c = count_verdicts(results);
  const std::uint64_t runs = results.empty() ? 0 : results.front().runs;
  std::string line = fmt::format(
      "{} of {} predicted values inconsistent with the closed loop (prediction and simulation errors "
      "combined); {} outside the 95% interval of the {} runs alone",
      c.inconsistent, c.values, c.outside, runs);
  if (c.held_out_values > 0)
    line += fmt::format("; held-out predictions: {} of {} inconsistent", c.held_out_inconsistent, c.held_out_values);
  return line;
}

void write_validation_json(const std::vector<ValidationResult>& results, const Scenario& sc, std::ostream& out) {
  ordered_json root;
  root["format"] = "tradeoff-validation";
  root["version"] = 2;
  root["tool_version"] = TRADEOFF_VERSION;
  root["scenario_name"] = sc.name;
  root["scenario_hash"] = sc.source_hash;
  root["confidence"] = 0.95;
  root["probability_interval"] = "wilson";
  root["mean_interval"] = "student_t";
  root["prediction_error"] = "delta_method";
  root["consistency"] = "|predicted - simulated| <= 1.96 sqrt(predicted_se^2 + simulated_se^2)";
  ordered_json list = ordered_json::array();
  for (const ValidationResult& r : results) {
    ordered_json j;
    j["name"] = r.name;
    j["schedule_file"] = r.schedule_file;
    j["runs"] = r.runs;
    j["seed"] = r.seed;
    j["predicted"] = keyed([&](Objective o) { return r.predicted.get(o); });
    j["predicted_se"] = keyed([&](Objective o) { return r.predicted_se.get(o); });
    j["predicted_ci95_low"] =
        keyed([&](Objective o) { return prediction_interval(o, r.predicted.get(o), r.predicted_se.get(o)).low; });
    j["predicted_ci95_high"] =
        keyed([&](Objective o) { return prediction_interval(o, r.predicted.get(o), r.predicted_se.get(o)).high; });
    j["simulated"] = keyed([&](Objective o) { return r.simulated(o).estimate; });
    j["ci95_half_width"] = keyed([&](Objective o) { return r.simulated(o).half_width(); });
    j["ci95_low"] = keyed([&](Objective o) { return r.simulated(o).low; });
    j["ci95_high"] = keyed([&](Objective o) { return r.simulated(o).high; });
    ordered_json outside = ordered_json::array();
    for (Objective o : r.outside_interval()) outside.push_back(objective_name(o));
    j["predicted_outside_ci95"] = outside;
    ordered_json consistent = ordered_json::object();
    ordered_json inconsistent = ordered_json::array();
    for (Objective o : all_objectives()) {
      consistent[objective_name(o)] = r.consistent(o);
      if (!r.consistent(o)) inconsistent.push_back(objective_name(o));
    }
    j["consistent"] = std::move(consistent);
    j["inconsistent"] = std::move(inconsistent);
    j["robust_bound"] = keyed([&](Objective o) { return r.robust_bound.get(o); });
    {
      ordered_json respected = ordered_json::object();
      for (Objective o : all_objectives())
        respected[objective_name(o)] =
            std::isfinite(r.robust_bound.get(o)) ? ordered_json(r.robust_respected(o)) : ordered_json(nullptr);
      j["robust_respected"] = std::move(respected);
    }
    if (r.held_out) {
      const Prediction& h = *r.held_out;
      ordered_json held;
      held["predicted"] = keyed([&](Objective o) { return h.value.get(o); });
      held["predicted_se"] = keyed([&](Objective o) { return h.se.get(o); });
      ordered_json bad = ordered_json::array();
      for (Objective o : r.held_out_inconsistent()) bad.push_back(objective_name(o));
      held["inconsistent"] = std::move(bad);
      j["held_out"] = std::move(held);
    } else {
      j["held_out"] = nullptr;
    }
    j["counts"] = {{"targ", r.targ_count}, {"coll", r.coll_count}, {"timeouts", r.timeouts}};
    list.push_back(std::move(j));
  }
  const VerdictCounts c = count_verdicts(results);
  root["schedules"] = std::move(list);
  root["verdict"] = {{"values", c.values}, {"inconsistent", c.inconsistent}, {"consistent", c.inconsistent == 0}};
  if (c.held_out_values > 0)
    root["held_out_verdict"] = {{"values", c.held_out_values},
                                {"inconsistent", c.held_out_inconsistent},
                                {"consistent", c.held_out_inconsistent == 0}};
  out << root.dump(2) << "\n";
}

void write_validation_csv(const std::vector<ValidationResult>& results, std::ostream& out) {
  out << "schedule,objective,runs,predicted,simulated,ci95_low,ci95_high,ci95_half_width,predicted_inside_ci95,"
         "predicted_se,consistent,held_out,held_out_se,held_out_consistent\n";
  for (const ValidationResult& r : results)
    for (Objective o : all_objectives()) {
      const Interval& iv = r.simulated(o);
      out << csv_field(r.name) << ',' << objective_name(o) << ',' << r.runs << ',' << plain_decimal(r.predicted.get(o)) << ','
          << plain_decimal(iv.estimate) << ',' << plain_decimal(iv.low) << ',' << plain_decimal(iv.high) << ','
          << plain_decimal(iv.half_width()) << ',' << (iv.contains(r.predicted.get(o)) ? "yes" : "no") << ','
          << plain_decimal_or_empty(r.predicted_se.get(o)) << ',' << (r.consistent(o) ? "yes" : "no") << ',';
      if (r.held_out) {
        const bool ok = prediction_consistent(iv, r.held_out->value.get(o), r.held_out->se.get(o));
        out << plain_decimal(r.held_out->value.get(o)) << ',' << plain_decimal_or_empty(r.held_out->se.get(o)) << ','
            << (ok ? "yes" : "no");
      } else {
        out << ",,";
      }
      out << '\n';
    }
}

std::string validation_table(const std::vector<ValidationResult>& results) {
  bool held = false;
  for (const ValidationResult& r : results) held = held || r.held_out.has_value();
  // With held-out predictions, two more columns: the value on the second MDP and its verdict.
  std::string s =
      std::string("| schedule | objective | predicted (MDP) | +- | simulated | 95% interval | difference | inside | "
                  "consistent |") +
      (held ? " held-out | held-out consistent |\n" : "\n") + "|---|---|---:|---:|---:|---|---:|:---:|:---:|" +
      (held ? "---:|:---:|\n" : "\n");
  for (const ValidationResult& r : results)
    for (Objective o : all_objectives()) {
      const Interval& iv = r.simulated(o);
      const double p = r.predicted.get(o);
      const std::string diff =
          is_probability(o) ? fmt::format("{:+.2f} pp", 100.0 * (iv.estimate - p))
                            : (p != 0.0 ? fmt::format("{:+.2f}%", 100.0 * (iv.estimate - p) / std::abs(p))
                                        : fmt::format("{:+.1f}", iv.estimate - p));
      s += fmt::format("| {} | {} | {} | {} | {} | [{}, {}] | {} | {} | {} |", markdown_text(r.name),
                       objective_name(o), format_objective(o, p), format_standard_error(o, r.predicted_se.get(o)),
                       format_objective(o, iv.estimate), format_objective(o, iv.low), format_objective(o, iv.high), diff,
                       iv.contains(p) ? "yes" : "no", r.consistent(o) ? "yes" : "**NO**");
      if (held) {
        if (r.held_out) {
          const double h = r.held_out->value.get(o);
          s += fmt::format(" {} ± {} | {} |", format_objective(o, h), format_standard_error(o, r.held_out->se.get(o)),
                           prediction_consistent(iv, h, r.held_out->se.get(o)) ? "yes" : "**NO**");
        } else {
          s += " - | - |";
        }
      }
      s += "\n";
    }
  return s;
}

void write_trajectory_data(const ValidationResult& result, std::ostream& out,
                           const std::vector<std::string>& modules) {
  out << "# sample closed-loop runs of schedule " << one_line_text(result.name) << ": time_s x_m y_m status";
  if (modules.size() < 2) {
    out << " (0 off, 1 booting, 2 on); one block per run\n";
  } else {
    out << " (0 off";
    for (std::size_t m = 0; m < modules.size(); ++m)
      out << ", " << 1 + 2 * m << " " << modules[m] << " booting, " << 2 + 2 * m << " " << modules[m] << " on";
    out << "); one block per run\n";
  }
  // One module keeps the codes 0, 1, 2; module m's are 1 + 2m (booting) and 2 + 2m (on).
  auto code = [&](const TrajectoryPoint& p) {
    const int s = static_cast<int>(p.status);
    return s == 0 || modules.size() < 2 ? s : s + 2 * static_cast<int>(p.module);
  };
  for (std::size_t r = 0; r < result.trajectories.size(); ++r) {
    if (r > 0) out << "\n\n";
    out << "# run " << r << "\n";
    for (const TrajectoryPoint& p : result.trajectories[r])
      out << fmt::format("{:.4f} {:.5f} {:.5f} {}\n", p.time_s, p.x_m, p.y_m, code(p));
  }
}

std::size_t write_collision_data(const ValidationResult& result, std::ostream& out) {
  out << "# where the sample closed-loop runs of schedule " << one_line_text(result.name)
      << " collided (the last point of the run in its trajectory file): x_m y_m run\n";
  std::size_t rows = 0;
  for (std::size_t r = 0; r < result.trajectories.size() && r < result.trajectory_collided.size(); ++r) {
    if (!result.trajectory_collided[r] || result.trajectories[r].empty()) continue;
    const TrajectoryPoint& p = result.trajectories[r].back();
    out << fmt::format("{:.5f} {:.5f} {}\n", p.x_m, p.y_m, r);
    ++rows;
  }
  return rows;
}

}  // namespace tradeoff

#include <filesystem>

#include "common/atomic_file.h"

namespace tradeoff {

std::vector<std::string> write_validation_outputs(const std::vector<ValidationResult>& results, const Scenario& sc,
                                                  const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  const fs::path out(out_dir);
  {
    AtomicFile f((out / "validation.json").string());
    write_validation_json(results, sc, f.stream());
    f.commit();
    written.push_back((out / "validation.json").string());
  }
  {
    AtomicFile f((out / "validation.csv").string());
    write_validation_csv(results, f.stream());
    f.commit();
    written.push_back((out / "validation.csv").string());
  }
  fs::create_directories(out / "trajectories");
  for (const ValidationResult& r : results) {
    const fs::path p = out / "trajectories" / (r.name + ".dat");
    AtomicFile f(p.string());
    write_trajectory_data(r, f.stream(), sc.mdp_module_names());
    f.commit();
    written.push_back(p.string());
  }
  return written;
}

}  // namespace tradeoff
