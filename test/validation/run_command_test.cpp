// `tradeoff run` on scenarios/tiny.yaml (small particle and run counts): every documented file
// is produced, the report's numbers are those of pareto.json and validation.json, and
// `tradeoff simulate` on a written schedule reproduces run's validation exactly.
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string run_tool(const std::string& args, int* status) {
  const std::string cmd = std::string(TRADEOFF_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  *status = p ? pclose(p) : -1;
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Cells of the Markdown table row whose first cell is `key` in the section after `heading`.
std::vector<std::string> row_cells(const std::string& text, const std::string& heading, const std::string& key,
                                   const std::string& second = "") {
  const std::size_t start = text.find(heading);
  if (start == std::string::npos) return {};
  std::istringstream in(text.substr(start));
  for (std::string line; std::getline(in, line);) {
    if (line.size() < 2 || line[0] != '|') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    if (!cells.empty() && cells[0] == key && (second.empty() || (cells.size() > 1 && cells[1] == second))) return cells;
  }
  return {};
}

std::string p4(double v) { return fmt::format("{:.4f}", std::abs(v) < 5e-13 ? 0.0 : v); }
std::string e1(double v) { return fmt::format("{:.1f}", std::abs(v) < 5e-13 ? 0.0 : v); }

class RunCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (fs::temp_directory_path() / fmt::format("tradeoff-run-command-test-{}", ::getpid())).string();
    fs::remove_all(dir_);
    if (!fs::exists(TRADEOFF_BINARY)) return;
    output_ = run_tool(fmt::format("run {}/scenarios/tiny.yaml -o {} --particles 400 --runs 300 -j 2",
                                   TRADEOFF_SOURCE_DIR, dir_),
                       &status_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    fs::remove_all(dir_ + "-simulate");
  }
  void SetUp() override {
    if (!fs::exists(TRADEOFF_BINARY)) GTEST_SKIP() << "the tradeoff executable is not built";
    ASSERT_EQ(status_, 0) << output_;
  }
  static inline std::string dir_, output_;
  static inline int status_ = -1;
};

// model-sched.prism selects the validated schedules with the numbers of model-robust.prism, then
// every Pareto vertex of pareto.json in its order.
TEST_F(RunCommand, ScheduleFixedModelListsTheValidatedSchedulesThenTheVertices) {
  const std::string text = slurp(fs::path(dir_) / "model-sched.prism");
  const std::string robust = slurp(fs::path(dir_) / "model-robust.prism");
  const auto pj = nlohmann::json::parse(slurp(fs::path(dir_) / "pareto.json"));
  const std::vector<std::string> validated = {"sigma_on", "sigma_off", "matched", "tradeoff"};
  for (std::size_t k = 0; k < validated.size(); ++k) {
    EXPECT_NE(text.find("//   " + std::to_string(k + 1) + ": " + validated[k] + "\n"), std::string::npos) << validated[k];
    EXPECT_NE(robust.find("//   " + std::to_string(k + 1) + ": the schedule " + validated[k] + " "), std::string::npos)
        << validated[k];
  }
  const std::size_t vertices = pj["vertices"].size();
  for (std::size_t v = 0; v < vertices; ++v)
    EXPECT_NE(text.find(fmt::format("//   {}: Pareto vertex {}\n", v + 5, v + 1)), std::string::npos) << v;
  EXPECT_NE(text.find(fmt::format("const int SCHEDULES = {};", 4 + vertices)), std::string::npos);
  EXPECT_NE(text.find("\ndtmc\n"), std::string::npos);
}

TEST_F(RunCommand, WritesEveryDocumentedFile) {
  const std::vector<std::string> files = {
      "scenario.hash", "scenario.yaml", "mdp.json", "model.prism", "model.props", "model-games.prism",
      "model-games.props", "model.tra", "model.sta", "model.lab", "model-sched.prism", "model-sched.props",
      "pareto.csv", "pareto.json",
      "design_points.csv", "schedules/sigma_on.csv", "schedules/sigma_off.csv", "schedules/matched.csv",
      "schedules/tradeoff.csv", "validation.json", "validation.csv", "trajectories/sigma_on.dat",
      "trajectories/sigma_off.dat", "trajectories/matched.dat", "trajectories/tradeoff.dat", "report.md",
      "figures/obstacles.dat", "figures/target.dat", "figures/waypoints.dat", "figures/front.dat",
      "figures/front_references.dat"};
  const std::string docs = slurp(fs::path(TRADEOFF_SOURCE_DIR) / "docs" / "outputs.md");
  for (const std::string& f : files) {
    EXPECT_TRUE(fs::exists(fs::path(dir_) / f)) << f;
    EXPECT_NE(docs.find("`" + f + "`"), std::string::npos) << f << " is not documented in docs/outputs.md";
  }
  if (fs::exists(fs::path(dir_) / "figures" / "gnuplot.log")) {
    for (const char* f : {"figures/workspace_sigma_on.svg", "figures/workspace_tradeoff.png", "figures/pareto_3d.svg",
                          "figures/pareto_projections.png"})
      EXPECT_TRUE(fs::exists(fs::path(dir_) / f)) << f;
    // The gnuplot jobs run side by side; their logs are joined in job order, none left behind.
    const std::string log = slurp(fs::path(dir_) / "figures" / "gnuplot.log");
    std::size_t headers = 0;
    for (std::size_t at = 0; (at = log.find("# ", at)) != std::string::npos; ++at)
      if (at == 0 || log[at - 1] == '\n') ++headers;
    EXPECT_EQ(headers, 10u) << "4 workspace figures and the front, each as SVG and PNG:\n" << log;
    EXPECT_EQ(log.find("# workspace.gp (svg)"), 0u);
    for (const auto& e : fs::directory_iterator(fs::path(dir_) / "figures"))
      EXPECT_EQ(e.path().filename().string().find("gnuplot.log.part"), std::string::npos) << e.path();
  }
}

TEST_F(RunCommand, ReportTablesEqualParetoJson) {
  const std::string report = slurp(fs::path(dir_) / "report.md");
  const auto pj = nlohmann::json::parse(slurp(fs::path(dir_) / "pareto.json"));
  ASSERT_FALSE(pj["vertices"].empty());
  for (const auto& v : pj["vertices"]) {
    const auto cells = row_cells(report, "## Pareto front", std::to_string(v["vertex"].get<int>()));
    ASSERT_GE(cells.size(), 5u) << "vertex " << v["vertex"];
    const auto& val = v["values"];
    const auto& se = v["standard_error"];
    EXPECT_EQ(cells[1], p4(val["P_targ"]) + " ± " + p4(se["P_targ"])) << "vertex " << v["vertex"];
    EXPECT_EQ(cells[2], p4(val["P_coll"]) + " ± " + p4(se["P_coll"]));
    EXPECT_EQ(cells[3], e1(val["E_energy"]) + " ± " + fmt::format("{:.2f}", se["E_energy"].get<double>()));
    EXPECT_EQ(cells[4], e1(val["E_energy_loc"]) + " ± " + fmt::format("{:.2f}", se["E_energy_loc"].get<double>()));
    // The 95% interval is the value +- 1.96 se, clipped to [0, 1] for a probability.
    for (const char* o : {"P_targ", "P_coll", "E_energy"}) {
      const double x = val[o], e = se[o];
      ASSERT_GT(e, 0.0) << o;
      EXPECT_NEAR(v["ci95_low"][o].get<double>(), std::max(0.0, x - 1.959963984540054 * e), 1e-9 * (1 + x)) << o;
      const double hi = x + 1.959963984540054 * e;
      EXPECT_NEAR(v["ci95_high"][o].get<double>(), o[0] == 'P' ? std::min(1.0, hi) : hi, 1e-9 * (1 + x)) << o;
    }
    EXPECT_EQ(cells[5], fmt::format("{:.1f}", v["saved_percent_vs_sigma_on"]["E_energy"].get<double>()));
  }
  const auto on = row_cells(report, "## Pareto front", "sigma_on");
  ASSERT_GE(on.size(), 5u);
  EXPECT_EQ(on[1], p4(pj["sigma_on"]["values"]["P_targ"]) + " ± " + p4(pj["sigma_on"]["standard_error"]["P_targ"]));
  EXPECT_EQ(on[3].substr(0, on[3].find(' ')), e1(pj["sigma_on"]["values"]["E_energy"]));
  if (pj["sigma_off"]["vertex"].is_number()) {
    const auto off = row_cells(report, "## Pareto front", std::to_string(pj["sigma_off"]["vertex"].get<int>()));
    ASSERT_FALSE(off.empty());
    EXPECT_NE(off.back().find("sigma_off"), std::string::npos);
  }
}

TEST_F(RunCommand, ReportValidationTableEqualsValidationJson) {
  const std::string report = slurp(fs::path(dir_) / "report.md");
  const auto vj = nlohmann::json::parse(slurp(fs::path(dir_) / "validation.json"));
  ASSERT_EQ(vj["schedules"].size(), 4u);
  std::vector<std::string> names;
  for (const auto& s : vj["schedules"]) {
    names.push_back(s["name"]);
    EXPECT_EQ(s["runs"], 300);
    for (const char* o : {"P_targ", "P_coll", "E_energy", "E_energy_loc", "E_duration"}) {
      ASSERT_TRUE(s["predicted"].contains(o) && s["simulated"].contains(o) && s["ci95_half_width"].contains(o)) << o;
      const auto cells = row_cells(report, "## Closed-loop validation", s["name"].get<std::string>(), o);
      ASSERT_GE(cells.size(), 9u) << s["name"] << " " << o;
      const bool prob = o[0] == 'P';
      auto f = [&](double v) { return prob ? p4(v) : e1(v); };
      EXPECT_EQ(cells[2], f(s["predicted"][o]));
      EXPECT_EQ(cells[3], prob ? p4(s["predicted_se"][o]) : fmt::format("{:.2f}", s["predicted_se"][o].get<double>()));
      EXPECT_EQ(cells[4], f(s["simulated"][o]));
      EXPECT_EQ(cells[5], "[" + f(s["ci95_low"][o]) + ", " + f(s["ci95_high"][o]) + "]");
      const double pred = s["predicted"][o], lo = s["ci95_low"][o], hi = s["ci95_high"][o];
      const bool inside = pred >= lo - 1e-9 && pred <= hi + 1e-9;
      EXPECT_EQ(cells[7], inside ? "yes" : "no");
      // The verdict with both errors, recomputed from the file's own numbers.
      const double se_p = s["predicted_se"][o], se_s = (hi - lo) / 2 / 1.959963984540054;
      const bool consistent = std::abs(pred - s["simulated"][o].get<double>()) <=
                              1.959963984540054 * std::sqrt(se_p * se_p + se_s * se_s) + 1e-9 * (1 + std::abs(pred));
      EXPECT_EQ(s["consistent"][o].get<bool>(), consistent) << s["name"] << " " << o;
      EXPECT_EQ(cells[8], consistent ? "yes" : "**NO**");
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"sigma_on", "sigma_off", "matched", "tradeoff"}));
  // The predicted values are the schedules' values on the MDP: sigma_on / sigma_off as in pareto.json.
  const auto pj = nlohmann::json::parse(slurp(fs::path(dir_) / "pareto.json"));
  EXPECT_DOUBLE_EQ(vj["schedules"][0]["predicted"]["E_energy"].get<double>(),
                   pj["sigma_on"]["values"]["E_energy"].get<double>());
  EXPECT_DOUBLE_EQ(vj["schedules"][1]["predicted"]["P_targ"].get<double>(),
                   pj["sigma_off"]["values"]["P_targ"].get<double>());
}

TEST_F(RunCommand, SimulateReproducesRunsValidation) {
  const std::string other = dir_ + "-simulate";
  fs::remove_all(other);
  fs::create_directories(other);
  for (const char* f : {"mdp.json", "scenario.yaml"}) fs::copy_file(fs::path(dir_) / f, fs::path(other) / f);
  int status = 0;
  const std::string out = run_tool(fmt::format("simulate {} --schedule {}/schedules/sigma_off.csv --runs 300 -j 1 -q",
                                               other, dir_),
                                   &status);
  ASSERT_EQ(status, 0) << out;
  const auto a = nlohmann::json::parse(slurp(fs::path(dir_) / "validation.json"));
  const auto b = nlohmann::json::parse(slurp(fs::path(other) / "validation.json"));
  ASSERT_EQ(b["schedules"].size(), 1u);
  EXPECT_EQ(b["schedules"][0]["name"], "sigma_off");
  EXPECT_EQ(b["schedules"][0]["simulated"], a["schedules"][1]["simulated"]);
  EXPECT_EQ(b["schedules"][0]["predicted"], a["schedules"][1]["predicted"]);
}

TEST_F(RunCommand, PrintsASummary) {
  EXPECT_NE(output_.find("Pareto vertices"), std::string::npos) << output_;
  EXPECT_NE(output_.find("sigma_on"), std::string::npos);
  EXPECT_NE(output_.find("report.md"), std::string::npos);
}

}  // namespace
