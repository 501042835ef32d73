#include "exporters/prism_props_writer.h"

#include <gtest/gtest.h>

#include <sstream>

#include "golden_files.h"
#include "sample_mdp.h"

namespace tradeoff::exporters {
namespace {

std::string props(bool games, bool duration) {
  std::ostringstream out;
  PropertyOptions o;
  o.duration_objective = duration;
  if (games)
    write_games_props(test::small_mdp(), out, o);
  else
    write_prism_props(test::small_mdp(), out, o);
  return out.str();
}

// Properties are the non-comment, non-constant, non-empty lines.
std::vector<std::string> properties(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.rfind("//", 0) != 0 && line.rfind("const ", 0) != 0) out.push_back(line);
  return out;
}

TEST(PrismPropsWriter, MatchesGoldenFiles) {
  test::expect_golden("small", "model.props", props(false, false));
  test::expect_golden("small", "model-games.props", props(true, false));
  test::expect_golden("small-duration", "model.props", props(false, true));
  test::expect_golden("small-duration", "model-games.props", props(true, true));
}

TEST(PrismPropsWriter, PrismPropertiesAreTheDocumentedQueries) {
  const auto p = properties(props(false, false));
  ASSERT_EQ(p.size(), 14u);
  EXPECT_EQ(p[0], "multi(R{\"energy\"}min=? [ C ], Pmax=? [ F \"targ\" ])");
  EXPECT_EQ(p[1], "multi(R{\"energy\"}min=? [ C ], Pmin=? [ F \"coll\" ])");
  EXPECT_EQ(p[2], "multi(Pmax=? [ F \"targ\" ], Pmin=? [ F \"coll\" ])");
  EXPECT_EQ(p[3], "multi(R{\"energy\"}min=? [ C ], P>=0.99 [ F \"targ\" ], P<=0.01 [ F \"coll\" ])");
  EXPECT_EQ(p[4], "multi(R{\"energy\"}min=? [ C ], R{\"targ_r\"}>=0.99 [ C ], R{\"coll_r\"}<=0.01 [ C ])");
  EXPECT_EQ(p[5], "Pmax=? [ F \"targ\" ]");
  EXPECT_EQ(p[6], "Pmin=? [ F \"coll\" ]");
  EXPECT_EQ(p[7], "multi(R{\"energy\"}min=? [ C ])");
  // The waypoint properties at the middle waypoint (n = 2: k = 1), over s so that the explicit
  // import runs them too: s_1^0 is state 1 (wp<1 is s<1), s_1^1 state 2.
  EXPECT_EQ(p[11], "Pmax=? [ s<1 U \"coll\" ]");
  EXPECT_EQ(p[12], "Pmin=? [ s<1 U \"coll\" ]");
  EXPECT_EQ(p[13], "Pmax=? [ F s=2 ]");
  EXPECT_EQ(properties(props(false, true)), p);  // the duration objective adds nothing to model.props
}

// The small MDP's choices take time, so model.props asks for E_duration even when the duration is
// not an objective; an MDP without durations (e.g. explicit files without a duration reward) does not.
TEST(PrismPropsWriter, DurationPropertiesWheneverTheMdpHasDurations) {
  const auto p = properties(props(false, false));
  EXPECT_EQ(p[9], "multi(R{\"duration\"}min=? [ C ])");
  EXPECT_EQ(p[10], "multi(R{\"energy\"}min=? [ C ], R{\"duration\"}min=? [ C ])");
  TriangularMdp timeless = test::small_mdp();
  for (StateId s = 0; s < timeless.state_count(); ++s)
    for (Choice& c : timeless.state(s).choices) c.duration_s = 0.0;
  EXPECT_FALSE(mdp_has_durations(timeless));
  EXPECT_TRUE(mdp_has_durations(test::small_mdp()));
  std::ostringstream out;
  write_prism_props(timeless, out);
  const auto q = properties(out.str());
  ASSERT_EQ(q.size(), 12u);
  for (const auto& line : q) EXPECT_EQ(line.find("duration"), std::string::npos) << line;
}

TEST(PrismPropsWriter, ScheduleModelPropertiesAreThePlainQueries) {
  std::ostringstream out;
  write_schedule_props(test::small_mdp(), out);
  const auto p = properties(out.str());
  EXPECT_EQ(p, (std::vector<std::string>{"P=? [ F \"targ\" ]", "P=? [ F \"coll\" ]", "R{\"energy\"}=? [ C ]",
                                         "R{\"energy_loc\"}=? [ C ]", "R{\"duration\"}=? [ C ]",
                                         "P=? [ wp<1 U \"coll\" ]", "P=? [ F (wp=1 & \"localized\") ]"}));
}

TEST(PrismPropsWriter, EveryPropertyHasANumberedComment) {
  for (bool games : {false, true}) {
    const std::string text = props(games, true);
    const auto p = properties(text);
    for (std::size_t k = 0; k < p.size(); ++k)
      EXPECT_NE(text.find("// " + std::to_string(k + 1) + ": "), std::string::npos) << k;
  }
}

TEST(PrismPropsWriter, GamesHaveTheThreeAndFourObjectiveParetoSets) {
  const auto three = properties(props(true, false));
  EXPECT_EQ(three[0], "<<robot>> (R{\"energy\"}<=e [ C ] & R{\"targ_r\"}>=x [ C ] & R{\"coll_r\"}<=c [ C ])");
  for (const auto& q : three) EXPECT_EQ(q.find("duration"), std::string::npos);
  const auto four = properties(props(true, true));
  EXPECT_EQ(four[1],
            "<<robot>> (R{\"energy\"}<=e [ C ] & R{\"duration\"}<=d [ C ] & R{\"targ_r\"}>=x [ C ] & R{\"coll_r\"}<=c [ C ])");
  EXPECT_NE(props(true, true).find("const double d = 0;"), std::string::npos);
}

}  // namespace
}  // namespace tradeoff::exporters
