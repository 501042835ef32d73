// The gnuplot scripts run on the data files the tool writes, and those files hold the rows they
// should (one polygon block per obstacle, one row per vertex, one block per recorded run).
// Skipped, visibly, where gnuplot is not installed.
#include "validation/figures.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "../abstraction/scenario_fixtures.h"
#include "abstraction/scenario_loader.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"
#include "validation/monte_carlo.h"
#include "validation/validation_files.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> data_rows(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  return rows;
}

std::size_t blank_separated_blocks(const fs::path& p) {
  std::ifstream in(p);
  std::size_t blocks = 0;
  bool in_block = false;
  for (std::string line; std::getline(in, line);) {
    const bool data = !line.empty() && line[0] != '#';
    if (data && !in_block) ++blocks;
    if (!line.empty() && line[0] == '#') continue;
    in_block = data;
  }
  return blocks;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tradeoff-figures-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(FigureData, WorkspaceFilesHoldEveryPolygonAndWaypoint) {
  const Scenario sc = load_scenario_text(
      testing::scenario_yaml({{"obstacles", "[{polygon: [[1, 1], [2, 1], [2, 2]]}, {polygon: [[5, 5], [6, 5], [6, 6], [5, 6]]}]"}}),
      "fixture.yaml");
  const fs::path d = fresh_dir("workspace");
  write_workspace_data(sc, d.string());
  EXPECT_EQ(blank_separated_blocks(d / "obstacles.dat"), 2u);
  EXPECT_EQ(data_rows(d / "obstacles.dat").size(), 4u + 5u);  // closed polygons
  EXPECT_EQ(data_rows(d / "target.dat").size(), sc.workspace.target.size() + 1);
  EXPECT_EQ(data_rows(d / "waypoints.dat").size(), sc.waypoints.size() + 1);  // x~_0 first
}

TEST(FigureData, FrontFileHasOneRowPerVertexAndTheReferences) {
  RandomTriangularOptions o;
  o.waypoints = 5;
  const TriangularMdp mdp = random_triangular_mdp(o);
  const ParetoReport rep =
      make_pareto_report(mdp, compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy}));
  const fs::path d = fresh_dir("front");
  write_front_data(rep, d.string());
  const auto rows = data_rows(d / "front.dat");
  ASSERT_EQ(rows.size(), rep.front.vertices.size());
  EXPECT_EQ(rows[0].substr(0, 2), "1 ");
  const auto refs = data_rows(d / "front_references.dat");
  ASSERT_EQ(refs.size(), 2u);
  EXPECT_EQ(refs[0].substr(0, 9), "sigma_on ");
  EXPECT_EQ(refs[1].substr(0, 10), "sigma_off ");
  EXPECT_EQ(front_columns(rep.front.objectives), "2 3 4");
}

TEST(FigureData, TrajectoryFileHasOneBlockPerRecordedRun) {
  ValidationResult r;
  r.name = "demo";
  r.trajectories = {{{0.0, 1.0, 1.0, LocalizationStatus::on}, {0.1, 1.1, 1.0, LocalizationStatus::off}},
                    {{0.0, 1.0, 1.0, LocalizationStatus::on}, {0.1, 1.0, 1.2, LocalizationStatus::booting},
                     {0.2, 1.0, 1.3, LocalizationStatus::on}}};
  const fs::path d = fresh_dir("traj");
  {
    std::ofstream out(d / "demo.dat");
    write_trajectory_data(r, out);
  }
  EXPECT_EQ(blank_separated_blocks(d / "demo.dat"), 2u);
  const auto rows = data_rows(d / "demo.dat");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[3], "0.1000 1.00000 1.20000 1");
}

// Runs every script of scripts/ on real data files and checks that each output is produced.
TEST(GnuplotScripts, ProduceSvgAndPngFiles) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed: figures not checked";
  const Scenario sc = load_scenario_text(testing::scenario_yaml(), "fixture.yaml");
  RandomTriangularOptions o;
  o.waypoints = 5;
  const TriangularMdp mdp = random_triangular_mdp(o);
  const ParetoReport rep = make_pareto_report(
      mdp, compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_duration}));
  ValidationResult r;
  r.name = "demo";
  r.trajectories = {{{0.0, 1.0, 1.0, LocalizationStatus::on}, {1.0, 2.0, 1.6, LocalizationStatus::off},
                     {2.0, 3.0, 2.4, LocalizationStatus::booting}, {3.0, 4.0, 3.0, LocalizationStatus::on}}};
  const fs::path d = fresh_dir("gnuplot");
  fs::create_directories(d / "trajectories");
  {
    std::ofstream out(d / "trajectories" / "demo.dat");
    write_trajectory_data(r, out);
  }
  const FigureSet set = make_run_figures(sc, rep, {r}, d.string());
  EXPECT_TRUE(set.notes.empty()) << set.notes.front();
  for (const char* f : {"workspace_demo.svg", "workspace_demo.png", "pareto_3d.svg", "pareto_3d.png",
                        "pareto_projections.svg", "pareto_projections.png"}) {
    EXPECT_TRUE(fs::exists(d / "figures" / f)) << f;
    if (fs::exists(d / "figures" / f)) {
      EXPECT_GT(fs::file_size(d / "figures" / f), 1000u) << f;
    }
  }
  EXPECT_EQ(set.files.size(), 6u);
}

}  // namespace
}  // namespace tradeoff
