// The gnuplot scripts run on the data files the tool writes, and those files hold the rows they
// should (one polygon block per obstacle, one row per vertex, one block per recorded run).
// Skipped, visibly, where gnuplot is not installed.
#include "validation/figures.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// Columns 7..16 of front.dat are the 95% intervals of the five objectives, in column order:
// the value -+ 1.96 standard errors, clipped to [0, 1] for a probability and at 0 for a reward.
TEST(FigureData, FrontFileHoldsEachVertexsIntervals) {
  RandomTriangularOptions o;
  o.waypoints = 5;
  const TriangularMdp mdp = random_triangular_mdp(o);
  const ParetoReport rep =
      make_pareto_report(mdp, compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy}));
  const fs::path d = fresh_dir("front-intervals");
  write_front_data(rep, d.string());
  const auto rows = data_rows(d / "front.dat");
  ASSERT_EQ(rows.size(), rep.front.vertices.size());
  const Objective order[] = {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_energy_loc,
                             Objective::e_duration};
  bool some_known = false;
  for (std::size_t v = 0; v < rows.size(); ++v) {
    std::istringstream in(rows[v]);
    std::vector<std::string> cells;
    for (std::string c; in >> c;) cells.push_back(c);
    ASSERT_EQ(cells.size(), 16u) << rows[v];
    for (std::size_t k = 0; k < 5; ++k) {
      const Objective ob = order[k];
      const double value = rep.front.vertices[v].values.get(ob), se = rep.front.vertices[v].standard_error.get(ob);
      EXPECT_NEAR(std::stod(cells[1 + k]), value, 1e-9 * (1 + std::abs(value)));
      const std::string& low = cells[6 + 2 * k];
      const std::string& high = cells[7 + 2 * k];
      if (!std::isfinite(se)) {
        EXPECT_EQ(low, "NaN");
        EXPECT_EQ(high, "NaN");
        continue;
      }
      some_known = true;
      const bool probability = ob == Objective::p_targ || ob == Objective::p_coll;
      const double lo = std::max(0.0, value - 1.959964 * se);
      const double hi = probability ? std::min(1.0, value + 1.959964 * se) : value + 1.959964 * se;
      EXPECT_NEAR(std::stod(low), lo, 1e-6 * (1 + std::abs(lo))) << objective_name(ob);
      EXPECT_NEAR(std::stod(high), hi, 1e-6 * (1 + std::abs(hi))) << objective_name(ob);
    }
  }
  EXPECT_TRUE(some_known) << "the random MDP carries counts: its probabilities have standard errors";
  const auto refs = data_rows(d / "front_references.dat");
  ASSERT_EQ(refs.size(), 2u);
  std::istringstream in(refs[0]);
  std::size_t cells = 0;
  for (std::string c; in >> c;) ++cells;
  EXPECT_EQ(cells, 16u);
}

// One row per recorded run that collided: its last point (where it collided) and its index.
TEST(FigureData, CollisionFileHoldsTheLastPointOfEachCollidedRun) {
  ValidationResult r;
  r.name = "demo";
  r.trajectories = {{{0.0, 1.0, 1.0, LocalizationStatus::on}, {0.1, 1.1, 1.0, LocalizationStatus::off}},
                    {{0.0, 1.0, 1.0, LocalizationStatus::on}, {0.1, 1.0, 1.2, LocalizationStatus::booting}},
                    {{0.0, 1.0, 1.0, LocalizationStatus::on}, {0.2, 2.5, 3.25, LocalizationStatus::on}}};
  r.trajectory_collided = {0, 1, 1};
  std::ostringstream out;
  EXPECT_EQ(write_collision_data(r, out), 2u);
  std::istringstream in(out.str());
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  EXPECT_EQ(rows, (std::vector<std::string>{"1.00000 1.20000 1", "2.50000 3.25000 2"}));
  r.trajectory_collided = {0, 0, 0};
  std::ostringstream none;
  EXPECT_EQ(write_collision_data(r, none), 0u);
  EXPECT_EQ(none.str().find('\n'), none.str().size() - 1) << "only the header";
}

// A whole image, checked by hand: PNG signature and IEND last, or an SVG closed at its end.
bool whole_image(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (p.extension() == ".png")
    return b.size() > 20 && b.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0 &&
           b.compare(b.size() - 8, 4, "IEND") == 0;
  const std::size_t end = b.find_last_not_of(" \n");
  return b.find("<svg") != std::string::npos && end != std::string::npos && b.compare(end - 5, 6, "</svg>") == 0;
}

TEST(GnuplotRun, FigureFileCompleteTellsWholeFromCutShort) {
  const fs::path d = fresh_dir("complete");
  std::ofstream(d / "a.svg") << "<?xml version=\"1.0\"?>\n<svg width=\"1\">\n</svg>\n\n";
  std::ofstream(d / "b.svg") << "<?xml version=\"1.0\"?>\n<svg width=\"1\">\n<g>\n";
  std::ofstream(d / "c.png", std::ios::binary)
      << std::string("\x89PNG\r\n\x1a\n", 8) << std::string(25, 'x') << std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  std::ofstream(d / "d.png", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << std::string(25, 'x');
  std::ofstream(d / "e.png");
  EXPECT_TRUE(figure_file_complete((d / "a.svg").string()));
  EXPECT_FALSE(figure_file_complete((d / "b.svg").string()));
  EXPECT_TRUE(figure_file_complete((d / "c.png").string()));
  EXPECT_FALSE(figure_file_complete((d / "d.png").string()));
  EXPECT_FALSE(figure_file_complete((d / "e.png").string()));
  EXPECT_FALSE(figure_file_complete((d / "missing.png").string()));
}

// gnuplot draws on when a data file is missing (it only warns): the figure is not made, the warning
// says why, and the half-true image is removed.
TEST(GnuplotScripts, AMissingDataFileIsAFailureNotAFigure) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed: figures not checked";
  const Scenario sc = load_scenario_text(testing::scenario_yaml(), "fixture.yaml");
  RandomTriangularOptions o;
  o.waypoints = 5;
  const TriangularMdp mdp = random_triangular_mdp(o);
  const ParetoReport rep =
      make_pareto_report(mdp, compute_pareto_front(mdp, {Objective::p_targ, Objective::p_coll, Objective::e_energy}));
  ValidationResult r;
  r.name = "demo";
  r.trajectories = {{{0.0, 1.0, 1.0, LocalizationStatus::on}, {1.0, 2.0, 1.6, LocalizationStatus::off}}};
  const fs::path d = fresh_dir("missing-data");  // no trajectories/demo.dat
  const FigureSet set = make_run_figures(sc, rep, {r}, d.string(), "OUT");
  EXPECT_EQ(set.missing, (std::vector<std::string>{"figures/workspace_demo.svg", "figures/workspace_demo.png"}));
  ASSERT_EQ(set.warnings.size(), 2u);
  EXPECT_TRUE(set.notes.empty());
  EXPECT_EQ(set.warnings[0].rfind("figures/workspace_demo.svg not made: gnuplot could not read a data file of workspace.gp", 0), 0u)
      << set.warnings[0];
  EXPECT_NE(set.warnings[0].find("trajectories/demo.dat"), std::string::npos) << set.warnings[0];
  EXPECT_NE(set.warnings[0].find("(log: OUT/figures/gnuplot.log)"), std::string::npos) << set.warnings[0];
  EXPECT_FALSE(fs::exists(d / "figures" / "workspace_demo.svg"));
  EXPECT_FALSE(fs::exists(d / "figures" / "workspace_demo.png"));
  EXPECT_EQ(set.files.size(), 4u);  // the front's figures
  for (const std::string& f : set.files) EXPECT_TRUE(whole_image(d / f)) << f;
}

// With two objectives there is no 3-D figure, and none is listed.
TEST(GnuplotScripts, TwoObjectivesGiveTheProjectionAlone) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed: figures not checked";
  const Scenario sc = load_scenario_text(testing::scenario_yaml(), "fixture.yaml");
  RandomTriangularOptions o;
  o.waypoints = 5;
  const TriangularMdp mdp = random_triangular_mdp(o);
  const ParetoReport rep = make_pareto_report(mdp, compute_pareto_front(mdp, {Objective::p_targ, Objective::e_energy}));
  const fs::path d = fresh_dir("two-objectives");
  const FigureSet set = make_run_figures(sc, rep, {}, d.string());
  EXPECT_TRUE(set.notes.empty()) << set.notes.front();
  EXPECT_EQ(set.files, (std::vector<std::string>{"figures/pareto_projections.svg", "figures/pareto_projections.png"}));
  for (const std::string& f : set.files) EXPECT_TRUE(whole_image(d / f)) << f;
  EXPECT_FALSE(fs::exists(d / "figures" / "pareto_3d.svg"));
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
  const std::string log = data_rows(d / "figures" / "gnuplot.log").empty() ? "" : "gnuplot printed something";
  EXPECT_EQ(log, "") << "gnuplot warned (a data file it could not read?)";
  for (const char* f : {"workspace_demo.svg", "workspace_demo.png", "pareto_3d.svg", "pareto_3d.png",
                        "pareto_projections.svg", "pareto_projections.png"}) {
    EXPECT_TRUE(fs::exists(d / "figures" / f)) << f;
    if (fs::exists(d / "figures" / f)) {
      EXPECT_GT(fs::file_size(d / "figures" / f), 1000u) << f;
      EXPECT_TRUE(whole_image(d / "figures" / f)) << f;
    }
  }
  EXPECT_EQ(set.files.size(), 6u);
}

}  // namespace
}  // namespace tradeoff
