// Design comparison on two synthetic MDPs: the same MDP against itself is "equal" everywhere,
// and a copy whose every energy is higher is dominated by the original at every bound; the
// default duration bounds computed by hand from given vertex durations, the domination lines'
// wording, and `tradeoff compare` using the derived bounds when none are given.
#include "validation/design_comparison.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "abstraction/mdp_json.h"

#include "common/input_error.h"
#include "solver/pareto_front.h"
#include "solver/random_mdp.h"
#include "solver/single_module.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;

FrontFile front_of(const TriangularMdp& mdp, const std::string& name) {
  const std::vector<Objective> objs = {Objective::p_targ, Objective::p_coll, Objective::e_energy, Objective::e_duration};
  const ParetoFront f = compute_pareto_front(mdp, objs);
  FrontFile ff;
  ff.scenario_name = name;
  ff.objectives = objs;
  for (const ParetoVertex& v : f.vertices) ff.vertices.push_back(v.values);
  return ff;
}

TriangularMdp sample(double extra_energy_j) {
  RandomTriangularOptions o;
  o.waypoints = 6;
  o.seed = 4;
  TriangularMdp m = random_triangular_mdp(o);
  for (StateId s = 0; s < m.state_count(); ++s)
    for (Choice& c : m.state(s).choices)
      if (c.energy_j > 0) c.energy_j += extra_energy_j;
  return m;
}

TEST(DurationBounds, ParseLessOrEqualAndEquality) {
  const auto b = parse_duration_bounds("<=130,120,=90", "--durations");
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].duration_s, 130.0);
  EXPECT_FALSE(b[0].equality);
  EXPECT_FALSE(b[1].equality);
  EXPECT_TRUE(b[2].equality);
  EXPECT_EQ(b[2].text(), "E_duration = 90 s");
  EXPECT_THROW(parse_duration_bounds("<=abc", "--durations"), InputError);
}

TEST(CompareDesigns, ADesignAgainstItselfIsEqualAndItsFrontsDominateEachOther) {
  const TriangularMdp m = sample(0.0);
  const FrontFile f = front_of(m, "a");
  ObjectiveValues mid = f.vertices.front();
  const double d = mid.duration_s * 1.01;
  const Comparison c = compare_designs(m, f, m, f, {{d, false}});
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_EQ(c.rows[0].verdict, "equal");
  EXPECT_EQ(c.a_dominated_by_b, c.a_vertices);
  EXPECT_EQ(c.b_dominated_by_a, c.b_vertices);
}

// A design with two modules against the same design that may switch on only one of them: every
// schedule of the second is one of the first, so the first's front reaches all of its vertices.
TEST(CompareDesigns, BothModulesReachEverythingOneModuleAlone) {
  RandomTriangularOptions o = two_module_options(6, 4, 2000);
  const TriangularMdp both = random_triangular_mdp(o);
  for (int m = 0; m < 2; ++m) {
    const TriangularMdp alone = restricted_to_module(both, m);
    const FrontFile fa = front_of(both, "both"), fb = front_of(alone, "alone");
    double longest = 0;
    for (const ObjectiveValues& v : fa.vertices) longest = std::max(longest, v.duration_s);
    for (const ObjectiveValues& v : fb.vertices) longest = std::max(longest, v.duration_s);
    const Comparison c = compare_designs(both, fa, alone, fb, {{longest + 1.0, false}});
    EXPECT_EQ(c.b_dominated_by_a, c.b_vertices) << "module " << m;
    // The row's energy is at each design's own best P_targ, so only the bests are ordered.
    EXPECT_GE(c.rows[0].a.p_targ_max, c.rows[0].b.p_targ_max - 1e-9);
    EXPECT_LE(c.rows[0].a.p_coll_min, c.rows[0].b.p_coll_min + 1e-9);
  }
}

TEST(CompareDesigns, HigherEnergyEverywhereIsDominated) {
  const TriangularMdp a = sample(0.0), b = sample(5.0);
  const FrontFile fa = front_of(a, "a"), fb = front_of(b, "b");
  double longest = 0;
  for (const ObjectiveValues& v : fa.vertices) longest = std::max(longest, v.duration_s);
  const Comparison c = compare_designs(a, fa, b, fb, {{longest + 1.0, false}});
  EXPECT_EQ(c.rows[0].verdict, "A dominates");
  EXPECT_LT(c.rows[0].a.energy_j, c.rows[0].b.energy_j);
  EXPECT_EQ(c.b_dominated_by_a, c.b_vertices);
  EXPECT_LT(c.a_dominated_by_b, c.a_vertices);
  const Comparison tight = compare_designs(a, fa, b, fb, {{1e-3, false}});
  EXPECT_EQ(tight.rows[0].verdict, "neither feasible");
}

FrontFile durations_front(const std::vector<double>& durations) {
  FrontFile f;
  for (double d : durations) {
    ObjectiveValues v;
    v.duration_s = d;
    f.vertices.push_back(v);
  }
  return f;
}

TEST(DurationBounds, DefaultsComeFromTheFrontsDurations) {
  // Longest vertex 64.2 s; the two fronts' shortest are 60.31 and 58, so 60.31 -> 60.4 s; the
  // midpoint of 60.4 and 64.2 is 62.3.
  auto b = default_duration_bounds(durations_front({61, 60.31, 64.2}), durations_front({58, 62.5}));
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].text(), "E_duration <= 64.2 s");
  EXPECT_EQ(b[1].text(), "E_duration <= 62.3 s");
  EXPECT_EQ(b[2].text(), "E_duration = 60.4 s");
  // Rounded up to three digits: 129.3 -> 130; A's shortest (95) is the larger; the midpoint
  // 112.5 -> 113.
  b = default_duration_bounds(durations_front({95, 129.3}), durations_front({88.01, 92}));
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].text(), "E_duration <= 130 s");
  EXPECT_EQ(b[1].text(), "E_duration <= 113 s");
  EXPECT_EQ(b[2].text(), "E_duration = 95 s");
  // All vertices alike: one <= bound and the equality.
  b = default_duration_bounds(durations_front({60}), durations_front({60}));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].text(), "E_duration <= 60 s");
  EXPECT_EQ(b[1].text(), "E_duration = 60 s");
  EXPECT_TRUE(default_duration_bounds(durations_front({}), durations_front({60})).empty());
}

TEST(CompareDesigns, DominationIsWordedSoThatTheCountsCannotContradictIt) {
  const TriangularMdp a = sample(0.0), b = sample(5.0);
  const FrontFile fa = front_of(a, "a"), fb = front_of(b, "b");
  const Comparison c = compare_designs(a, fa, b, fb, default_duration_bounds(fa, fb));
  ASSERT_EQ(c.b_dominated_by_a, c.b_vertices);
  const std::string md = comparison_markdown(c);
  EXPECT_NE(md.find(fmt::format("A dominates B: A's front reaches all {} of B's vertices", c.b_vertices)),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("weakly dominated"), std::string::npos) << md;
  EXPECT_NE(md.find(fmt::format("B's front reaches {} of A's {} vertices", c.a_dominated_by_b, c.a_vertices)),
            std::string::npos)
      << md;
  // B's front can reach A's vertices only where the fronts touch; said as ties when it does.
  if (c.a_dominated_by_b == 1) {
    EXPECT_NE(md.find("is a point both designs achieve"), std::string::npos) << md;
  } else if (c.a_dominated_by_b > 1) {
    EXPECT_NE(md.find("are points both designs achieve"), std::string::npos) << md;
  }
  // A design against itself: the fronts coincide, no dominance claimed.
  const std::string same = comparison_markdown(compare_designs(a, fa, a, fa, default_duration_bounds(fa, fa)));
  EXPECT_NE(same.find("The fronts coincide"), std::string::npos) << same;
  EXPECT_EQ(same.find("dominates A"), std::string::npos) << same;
}

TEST(CompareDesigns, TouchingFrontsAreTiesNotWinsOfTheDominatedDesign) {
  // B pays more only for `sbo`: every vertex of B without a boot is also one of A's.
  const TriangularMdp a = sample(0.0);
  TriangularMdp b = a;
  for (StateId s = 0; s < b.state_count(); ++s)
    for (Choice& ch : b.state(s).choices)
      if (ch.action == Action::sbo) ch.energy_j += 50.0;
  const FrontFile fa = front_of(a, "a"), fb = front_of(b, "b");
  const Comparison c = compare_designs(a, fa, b, fb, default_duration_bounds(fa, fb));
  ASSERT_EQ(c.b_dominated_by_a, c.b_vertices);
  ASSERT_LT(c.a_dominated_by_b, c.a_vertices);
  ASSERT_GT(c.a_dominated_by_b, 0u) << "no shared vertex: the case does not test the ties";
  const std::string md = comparison_markdown(c);
  EXPECT_NE(md.find("A dominates B"), std::string::npos) << md;
  EXPECT_NE(md.find("both designs achieve (the fronts touch there), not"), std::string::npos) << md;
}

TEST(CompareDesigns, NeitherDominatingSaysWhatIsOutOfReachOnEachSide) {
  // B's `on` costs more and its `off` less: each design has vertices the other cannot match.
  const TriangularMdp a = sample(0.0);
  TriangularMdp b = a;
  for (StateId s = 0; s < b.state_count(); ++s)
    for (Choice& ch : b.state(s).choices) {
      if (ch.action == Action::on) ch.energy_j += 30.0;
      if (ch.action == Action::off && ch.energy_j > 5.0) ch.energy_j -= 5.0;
    }
  const FrontFile fa = front_of(a, "a"), fb = front_of(b, "b");
  const Comparison c = compare_designs(a, fa, b, fb, default_duration_bounds(fa, fb));
  ASSERT_LT(c.a_dominated_by_b, c.a_vertices);
  ASSERT_LT(c.b_dominated_by_a, c.b_vertices);
  const std::string md = comparison_markdown(c);
  const std::size_t a_out = c.a_vertices - c.a_dominated_by_b, b_out = c.b_vertices - c.b_dominated_by_a;
  EXPECT_NE(md.find(fmt::format("Neither front dominates the other on all of these objectives: {} of A's {} vertices {} "
                                "out of reach of B's front and {} of B's {} out of reach of A's",
                                a_out, c.a_vertices, a_out == 1 ? "is" : "are", b_out, c.b_vertices)),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find(" dominates A:"), std::string::npos) << md;
  EXPECT_EQ(md.find(" dominates B:"), std::string::npos) << md;
}

TEST(CompareCommand, DerivesTheBoundsWhenNoneAreGivenAndSaysSo) {
  const fs::path root = fs::temp_directory_path() / ("compare_cli_" + std::to_string(::getpid()));
  fs::remove_all(root);
  for (const char* d : {"a", "b"}) {
    fs::create_directories(root / d);
    write_mdp_json(sample(d[0] == 'a' ? 0.0 : 5.0), (root / d / "mdp.json").string());
    const std::string cmd = std::string(TRADEOFF_BINARY) + " pareto " + (root / d).string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  }
  const std::string cmd = std::string(TRADEOFF_BINARY) + " compare " + (root / "a").string() + " " +
                          (root / "b").string() + " -o " + (root / "c").string() + " --no-figures > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(root / "c" / "compare.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const FrontFile fa = read_front_json((root / "a" / "pareto.json").string());
  const FrontFile fb = read_front_json((root / "b" / "pareto.json").string());
  const auto expected = default_duration_bounds(fa, fb);
  ASSERT_FALSE(expected.empty());
  EXPECT_NE(md.find("Duration bounds (no `--durations` given): " + expected[0].text()), std::string::npos) << md;
  for (const DurationBound& b : expected) EXPECT_NE(md.find("| " + b.text() + " | A "), std::string::npos) << md;
  EXPECT_EQ(md.find("E_duration <= 130 s"), std::string::npos) << md;
  // Given bounds are used as they are, without the sentence.
  const std::string given = std::string(TRADEOFF_BINARY) + " compare " + (root / "a").string() + " " +
                            (root / "b").string() + " -o " + (root / "c").string() +
                            " --no-figures --durations '<=130,<=120,=90' > /dev/null 2>&1";
  ASSERT_EQ(std::system(given.c_str()), 0);
  std::ifstream in2(root / "c" / "compare.md");
  const std::string md2((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  EXPECT_NE(md2.find("| E_duration <= 130 s | A "), std::string::npos) << md2;
  EXPECT_EQ(md2.find("Duration bounds (no"), std::string::npos) << md2;
  fs::remove_all(root);
}

}  // namespace
}  // namespace tradeoff
