// pareto.csv / pareto.json from a PRISM-games front: the embedded solver's csv format, the
// solver recorded in the json, vertices sorted best first whatever order PRISM-games printed.
#include "driver/prism_pareto_files.h"

#include <sstream>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace tradeoff {
namespace {

using ::testing::HasSubstr;

PrismParetoResult tiny_result() {
  PrismParetoResult r;
  r.solver = "PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)";
  r.objectives = {Objective::p_targ, Objective::p_coll, Objective::e_energy};
  r.property = "<<robot>> (...)";
  // The printed order of outg_p1_pareto_eps0.log: (E, P_targ, P_coll) = (5, .98, .02), ...
  for (auto [e, t, c] : std::vector<std::tuple<double, double, double>>{
           {5.0, 0.98, 0.02}, {3.5, 0.8, 0.0}, {1.9, 0.855, 0.145}, {2.35, 0.891, 0.1}}) {
    ObjectiveValues v;
    v.energy_j = e;
    v.p_targ = t;
    v.p_coll = c;
    r.vertices.push_back(v);
  }
  r.rays = {{0, 0, 1}, {-1, 0, 0}};
  return r;
}

TEST(PrismParetoFiles, CsvInTheEmbeddedFormatSortedBestFirst) {
  PrismParetoResult r = tiny_result();
  sort_vertices(r);
  std::ostringstream csv;
  write_prism_pareto_csv(r, csv);
  // Best P_targ first (the first objective), as the embedded solver orders its vertices.
  EXPECT_EQ(csv.str(),
            "vertex,P_targ,P_coll,E_energy\n"
            "1,0.98,0.02,5\n"
            "2,0.891,0.1,2.35\n"
            "3,0.855,0.145,1.9\n"
            "4,0.8,0,3.5\n");
}

TEST(PrismParetoFiles, JsonRecordsTheSolver) {
  PrismParetoResult r = tiny_result();
  sort_vertices(r);
  std::ostringstream out;
  write_prism_pareto_json(r, out);
  auto json = nlohmann::json::parse(out.str());
  EXPECT_EQ(json["format"], "tradeoff-pareto");
  EXPECT_EQ(json["solver"], "PRISM-games 3.2.5-dev (based on PRISM 4.10.2-dev)");
  EXPECT_EQ(json["pareto_epsilon"], 0.0);
  EXPECT_EQ(json["objectives"], nlohmann::json({"P_targ", "P_coll", "E_energy"}));
  ASSERT_EQ(json["vertices"].size(), 4u);
  EXPECT_EQ(json["vertices"][0]["values"]["E_energy"], 5.0);
  EXPECT_TRUE(json["vertices"][0]["schedule"].is_null());
  EXPECT_EQ(json["rays"][0], nlohmann::json({-1, 0, 0}));
}

TEST(PrismParetoFiles, TableNamesTheSolver) {
  std::string table = prism_pareto_table(tiny_result());
  EXPECT_THAT(table, HasSubstr("PRISM-games 3.2.5-dev"));
  EXPECT_THAT(table, HasSubstr("0.980000"));
  EXPECT_THAT(table, HasSubstr("5.000"));
}

}  // namespace
}  // namespace tradeoff
