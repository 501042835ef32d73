#include "exporters/dot_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "common/input_error.h"
#include "golden_files.h"
#include "sample_mdp.h"
#include "solver/random_mdp.h"

namespace tradeoff::exporters {
namespace {

TEST(DotWriter, MatchesGoldenFile) {
  std::ostringstream out;
  write_dot(test::small_mdp(), out);
  test::expect_golden("small", "model.dot", out.str());
}

TEST(DotWriter, PlacesColumnsByDecisionPointAndRowsByLastLocalization) {
  std::ostringstream out;
  write_dot(test::small_mdp(), out);
  const std::string t = out.str();
  EXPECT_NE(t.find("{ rank=same; s1 [label=<s<SUB>1</SUB><SUP>0</SUP>>, pos=\"110,0!\"]; "
                   "s2 [label=<s<SUB>1</SUB><SUP>1</SUP>>, pos=\"110,-80!\"]; }"),
            std::string::npos) << t;
  EXPECT_NE(t.find("s0 -> s2 [label=\"on 9/10\""), std::string::npos);
  EXPECT_NE(t.find("s3 -> s4 [style=invis]"), std::string::npos);  // s_2^0 above s_2^1
}

// Two modules: column i holds s_i^0, then s_i^{j,gnss}, s_i^{j,lidar} for each j; edges name the module.
TEST(DotWriter, GivesEachModuleItsRowAndNamesItsActions) {
  const TriangularMdp mdp = random_triangular_mdp(two_module_options(3, 1));
  std::ostringstream out;
  write_dot(mdp, out);
  const std::string t = out.str();
  // Row 1: s1 = s_1^0, s2 = s_1^{1,gnss}, s3 = s_1^{1,lidar}.
  EXPECT_NE(t.find("{ rank=same; s1 [label=<s<SUB>1</SUB><SUP>0</SUP>>, pos=\"110,0!\"]; "
                   "s2 [label=<s<SUB>1</SUB><SUP>1,gnss</SUP>>, pos=\"110,-80!\"]; "
                   "s3 [label=<s<SUB>1</SUB><SUP>1,lidar</SUP>>, pos=\"110,-160!\"]; }"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("s0 -> s3 [label=\"on:lidar "), std::string::npos) << t;
  EXPECT_NE(t.find("s2 -> s3 [style=invis]"), std::string::npos) << t;
  EXPECT_NE(t.find("one row per module"), std::string::npos) << t;
}

TEST(DotWriter, RefusesLargeModelsUnlessForced) {
  TriangularMdp big(20, 10);  // 234 states
  std::ostringstream out;
  EXPECT_THAT([&] { write_dot(big, out); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "the MDP has 234 states, more than the 150 a drawing stays readable with; pass --force")));
  EXPECT_TRUE(out.str().empty());
  DotOptions force;
  force.force = true;
  EXPECT_NO_THROW(write_dot(big, out, force));
  EXPECT_NE(out.str().find("digraph mdp"), std::string::npos);
}

}  // namespace
}  // namespace tradeoff::exporters
