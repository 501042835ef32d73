// Hostile inputs that the bad-input corpus cannot show through the CLI alone: a scenario whose
// noise makes the filter's numbers meaningless must stop the abstraction quickly with the field
// at fault, and text from an input (a scenario name read back from mdp.json, a file name) must
// not add a line to any generated file, whichever writer it reaches.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "abstraction/scenario_loader.h"
#include "abstraction/simulation_setup.h"
#include "common/input_error.h"
#include "common/one_line_text.h"
#include "exporters/export_all.h"
#include "test/abstraction/scenario_fixtures.h"
#include "test/exporters/sample_mdp.h"
#include "test/reliability/scratch_dir.h"
#include "validation/figures.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& sigma_w) {
  const Scenario sc = load_scenario_text(testing::scenario_yaml({{"sigma_w", sigma_w}}), "noisy.yaml");
  try {
    const SimulationSetup setup(sc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HostileScenario, HugeProcessNoiseStopsTheChainNamingTheLawAndTheField) {
  const auto start = std::chrono::steady_clock::now();
  for (const char* sigma_w : {"1e150", "1e30", "1e6"}) {
    SCOPED_TRACE(sigma_w);
    const std::string message = error_of(sigma_w);
    EXPECT_NE(message.find("noisy.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("field 'process_noise.sigma_w'"), std::string::npos) << message;
    EXPECT_NE(message.find("law 1 (toward waypoint 1, trajectory.waypoints[0])"), std::string::npos) << message;
    EXPECT_NE(message.find("expected a smaller process_noise.sigma_w"), std::string::npos) << message;
  }
  // Before the check the Riccati iteration ran 200000 rounds per call here: minutes.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(error_of("0.01"), "");  // the fixture itself is fine
}

// Every line of every file under `dir`.
std::vector<std::string> all_lines(const std::string& dir) {
  std::vector<std::string> lines;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path());
    for (std::string l; std::getline(in, l);) lines.push_back(e.path().filename().string() + ": " + l);
  }
  return lines;
}

TEST(HostileText, AScenarioNameWithNewlinesAddsNoLineToAnyExportedFile) {
  TriangularMdp mdp = test::small_mdp();
  mdp.provenance().scenario_name = "evil\nmodule evil\n  s : [0..1] init 0;\nendmodule\r\n// ";
  mdp.provenance().tool_version = "0.1\nlabel \"x\" = true;";
  testing::ScratchDir dir;
  (void)exporters::export_all(mdp, dir.path(), exporters::ExportFormats::all(), {});
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file() ? 1 : 0;
  EXPECT_GE(files, 8u);  // model.prism, .props, games, explicit files, dot
  for (const std::string& line : all_lines(dir.path())) {
    const std::string text = line.substr(line.find(": ") + 2);
    EXPECT_NE(text.rfind("module evil", 0), 0u) << line;
    EXPECT_NE(text.rfind("endmodule\r", 0), 0u) << line;
    EXPECT_NE(text.rfind("label \"x\"", 0), 0u) << line;
    EXPECT_EQ(text.find('\r'), std::string::npos) << line;
  }
}

TEST(HostileText, WritersEscapeControlCharactersQuoteCsvAndMarkdown) {
  EXPECT_EQ(one_line_text("tiny"), "tiny");  // valid names are written as they are
  EXPECT_EQ(one_line_text("a\nb\tc\x7f"), "a\\x0ab\\x09c\\x7f");
  EXPECT_EQ(csv_field("sigma_on"), "sigma_on");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"x\"\n"), "\"say \"\"x\"\"\\x0a\"");
  EXPECT_EQ(markdown_text("a|b\n# c"), "a\\|b\\x0a# c");
  // gnuplot: a newline would end the -e command and start another (gnuplot can run `system`).
  EXPECT_EQ(gnuplot_quote("t'\nsystem('x')"), "'t''\\x0asystem(''x'')'");
}

}  // namespace
}  // namespace tradeoff
