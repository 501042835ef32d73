// Figures for any output path: `run`, `compare` and `sweep` write into a directory whose name
// holds both quotes, `$(...)`, a backslash, a tab and a newline, and every figure their report
// links exists and is a whole image drawn from its data (gnuplot read every data file). And when
// gnuplot fails, the user is told why on stderr and the report names the figure without linking it.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <set>
#include <sstream>
#include <stdlib.h>

#include "../cli/cli_runner.h"
#include "scratch_dir.h"

namespace {

using tradeoff::testing::list_tree;
using tradeoff::testing::run_cli;
using tradeoff::testing::ScratchDir;
using tradeoff::testing::slurp;
namespace fs = std::filesystem;

const std::string kHostileName = "q'd\"x$(touch HACKED)\\b\tt\nn";

bool gnuplot_in_path() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / "gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

// A whole PNG: the signature, an IHDR chunk with a non-zero size, and the IEND chunk last.
bool is_png(const std::string& bytes) {
  if (bytes.size() < 8 + 25 + 12 || bytes.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) return false;
  if (bytes.compare(12, 4, "IHDR") != 0) return false;
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return be32(16) > 0 && be32(20) > 0 && bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
}

// A whole SVG document: an <svg element, closed at the end.
bool is_svg(const std::string& bytes) {
  const std::size_t end = bytes.find_last_not_of(" \t\r\n");
  return bytes.find("<svg") != std::string::npos && end != std::string::npos && end >= 5 &&
         bytes.compare(end - 5, 6, "</svg>") == 0;
}

// Every link target of a Markdown text below figures/: [x](figures/...) and ![x](figures/...).
std::vector<std::string> figure_links(const std::string& md) {
  std::vector<std::string> links;
  const std::regex link(R"(\]\((figures/[^)]+)\))");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it)
    links.push_back((*it)[1].str());
  return links;
}

// Each linked SVG and its PNG beside it are whole images.
void expect_whole_figures(const fs::path& dir, const std::vector<std::string>& links) {
  for (const std::string& l : links) {
    ASSERT_EQ(fs::path(l).extension(), ".svg") << l;
    EXPECT_TRUE(is_svg(slurp((dir / l).string()))) << l;
    const fs::path png = dir / fs::path(l).replace_extension(".png");
    EXPECT_TRUE(is_png(slurp(png.string()))) << png.filename();
  }
}

class FigurePaths : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gnuplot_in_path()) GTEST_SKIP() << "gnuplot not installed: figures not checked";
  }
  std::string tiny() const { return std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml"; }
  ScratchDir scratch_;
};

TEST_F(FigurePaths, RunDrawsEveryFigureItLinksWhateverTheOutputPath) {
  const fs::path out = fs::path(scratch_.path()) / kHostileName;
  const auto r = run_cli({"run", tiny(), "-o", out.string(), "--particles", "300", "--runs", "150", "-j", "2", "-q"},
                         scratch_.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("not made"), std::string::npos) << r.err;
  const std::vector<std::string> links = figure_links(slurp((out / "report.md").string()));
  const std::set<std::string> linked(links.begin(), links.end());
  const std::set<std::string> expected = {"figures/workspace_sigma_on.svg", "figures/workspace_sigma_off.svg",
                                          "figures/workspace_matched.svg",  "figures/workspace_tradeoff.svg",
                                          "figures/pareto_3d.svg",          "figures/pareto_projections.svg"};
  EXPECT_EQ(linked, expected);
  expect_whole_figures(out, links);
  // gnuplot warns, and draws on, when it cannot open a data file: the log must hold no warning.
  const std::string log = slurp((out / "figures" / "gnuplot.log").string());
  EXPECT_EQ(log.find("warning"), std::string::npos) << log;
  EXPECT_EQ(log.find("Cannot find"), std::string::npos) << log;
  for (const std::string& f : list_tree(scratch_.path())) EXPECT_NE(fs::path(f).filename(), "HACKED") << f;
}

TEST_F(FigurePaths, CompareDrawsItsFigureWhateverTheOutputPath) {
  const fs::path a = fs::path(scratch_.path()) / (kHostileName + "a");
  const fs::path cmp = fs::path(scratch_.path()) / (kHostileName + "cmp");
  ASSERT_EQ(run_cli({"run", tiny(), "-o", a.string(), "--particles", "200", "--runs", "50", "--no-figures", "-q"},
                    scratch_.path())
                .exit_code,
            0);
  const auto r = run_cli({"compare", a.string(), a.string(), "-o", cmp.string()}, scratch_.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("not made"), std::string::npos) << r.err;
  expect_whole_figures(cmp, {"figures/compare_fronts.svg"});
  for (const std::string& f : list_tree(scratch_.path())) EXPECT_NE(fs::path(f).filename(), "HACKED") << f;
}

TEST_F(FigurePaths, SweepDrawsEveryFigureItLinksWhateverTheOutputPath) {
  const std::string sweep = scratch_ / "s.yaml";
  std::ofstream(sweep) << "name: tiny-sweep\nbase: " << tiny()
                       << "\nset:\n  abstraction.particles: 200\naxes:\n  localization_module.on_power_w: [4, 8]\n"
                          "requirements: [P_targ >= 0.5]\nrun: {runs: 50, figures: true}\n";
  const fs::path out = fs::path(scratch_.path()) / kHostileName;
  const auto r = run_cli({"sweep", sweep, "-o", out.string(), "-j", "2", "-q"}, scratch_.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("not made"), std::string::npos) << r.err;
  const std::vector<std::string> links = figure_links(slurp((out / "sweep.md").string()));
  const std::set<std::string> linked(links.begin(), links.end());
  EXPECT_EQ(linked, (std::set<std::string>{"figures/energy_by_localization_module_on_power_w.svg", "figures/fronts.svg"}));
  expect_whole_figures(out, links);
  // Each design is a `tradeoff run` below OUT: its figures too.
  for (const char* d : {"d1", "d2"}) {
    const fs::path design = out / "designs" / d;
    const std::vector<std::string> design_links = figure_links(slurp((design / "report.md").string()));
    EXPECT_EQ(design_links.size(), 6u) << d;
    expect_whole_figures(design, design_links);
  }
  for (const std::string& f : list_tree(scratch_.path())) EXPECT_NE(fs::path(f).filename(), "HACKED") << f;
}

// A gnuplot that fails (here a script with an error after its first figure is under way) is
// reported with gnuplot's own message and the log's path; the report names the figures it
// could not make instead of linking them, and no half-written image is left.
TEST_F(FigurePaths, FailingGnuplotIsReportedAndLeavesNoDanglingLink) {
  const fs::path scripts = fs::path(scratch_.path()) / "scripts";
  fs::create_directories(scripts);
  fs::copy_file(fs::path(TRADEOFF_SOURCE_DIR) / "scripts" / "workspace.gp", scripts / "workspace.gp");
  std::ofstream(scripts / "pareto_front.gp")
      << "ext = fmt eq 'png' ? '.png' : '.svg'\n"
         "if (fmt eq 'png') { set terminal pngcairo } else { set terminal svg }\n"
         "set output out.'_3d'.ext\nplot x\nset output out.'_projections'.ext\nplot no_such_function(x)\n";
  const fs::path out = fs::path(scratch_.path()) / kHostileName;
  const std::string scripts_dir = scripts.string();
  const auto r = run_cli({"run", tiny(), "-o", out.string(), "--particles", "200", "--runs", "50", "-q"},
                         scratch_.path(), [&] { ::setenv("TRADEOFF_SCRIPTS_DIR", scripts_dir.c_str(), 1); });
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Both formats failed, each said so once, with gnuplot's message and where its log is.
  EXPECT_NE(r.err.find("figures/pareto_3d.svg, figures/pareto_projections.svg not made: gnuplot failed on pareto_front.gp"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("no_such_function"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/figures/gnuplot.log)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".partial-"), std::string::npos) << "the log is named where it ends up: " << r.err;
  const std::string report = slurp((out / "report.md").string());
  const std::vector<std::string> links = figure_links(report);
  EXPECT_EQ(links.size(), 4u) << report;  // the workspace figures
  expect_whole_figures(out, links);
  EXPECT_NE(report.find("- figures/pareto_3d.svg was not made: gnuplot failed (figures/gnuplot.log)"), std::string::npos)
      << report;
  EXPECT_NE(report.find("- figures/pareto_projections.svg was not made"), std::string::npos) << report;
  for (const char* f : {"pareto_3d.svg", "pareto_3d.png", "pareto_projections.svg", "pareto_projections.png"})
    EXPECT_FALSE(fs::exists(out / "figures" / f)) << f;
}

}  // namespace
