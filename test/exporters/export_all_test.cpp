#include "exporters/export_all.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "common/input_error.h"
#include "exporters/prism_model_writer.h"
#include "golden_files.h"
#include "sample_mdp.h"

namespace tradeoff::exporters {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(ExportFormats, ParsesListsAndAll) {
  const ExportFormats f = ExportFormats::parse("prism,explicit");
  EXPECT_TRUE(f.prism);
  EXPECT_TRUE(f.explicit_files);
  EXPECT_FALSE(f.props || f.games || f.dot);
  const ExportFormats a = ExportFormats::parse("all");
  EXPECT_TRUE(a.prism && a.props && a.games && a.explicit_files && a.dot && a.dot_only_if_small && a.robust);
  EXPECT_TRUE(a.sched);
  EXPECT_TRUE(ExportFormats::parse("robust").robust);
  EXPECT_TRUE(ExportFormats::parse("sched").sched);
  EXPECT_FALSE(ExportFormats::parse("dot").dot_only_if_small);
  EXPECT_THAT([] { ExportFormats::parse("prism,storm"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("unknown format \"storm\"")));
  EXPECT_THAT([] { ExportFormats::parse(""); }, ::testing::Throws<InputError>());
}

TEST(ExportAll, WritesEveryFormatAndTheSameBytesAsTheSingleWriters) {
  const std::string dir = test::temp_dir("all") + "/out/nested";
  const ExportResult r = export_all(test::small_mdp(), dir);
  const std::vector<std::string> names = {"model.prism", "model.props", "model-games.prism", "model-games.props",
                                          "model.tra", "model.sta", "model.lab", "model-energy.trew",
                                          "model-energy_loc.trew", "model-duration.trew", "model.dot"};
  ASSERT_EQ(r.files.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(fs::path(r.files[k]).filename().string(), names[k]);
    test::expect_golden("small", names[k], test::read_file(r.files[k]));
  }
  // The hand-made MDP has rewards but no spread: no interval MDP, and a note says why; no schedule
  // was given, so no schedule-fixed model either.
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_THAT(r.notes[0], HasSubstr("model-robust.prism not written"));
  EXPECT_THAT(r.notes[1], HasSubstr("model-sched.prism not written"));
  EXPECT_FALSE(fs::exists(dir + "/model-robust.prism"));
  EXPECT_FALSE(fs::exists(dir + "/model-sched.prism"));
}

TEST(ExportAll, WritesTheScheduleFixedModelOfTheGivenSchedules) {
  const TriangularMdp mdp = test::small_mdp();
  ExportOptions o;
  FixedSchedule first{"first choices", {}};
  for (const MdpState& st : mdp.states()) {
    first.probability.emplace_back(st.choices.size(), 0.0);
    first.probability.back()[0] = 1.0;
  }
  o.schedules = {first};
  const std::string dir = test::temp_dir("sched");
  const ExportResult r = export_all(mdp, dir, ExportFormats::parse("sched"), o);
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_EQ(fs::path(r.files[0]).filename(), "model-sched.prism");
  EXPECT_EQ(fs::path(r.files[1]).filename(), "model-sched.props");
  std::ostringstream model, props;
  write_schedule_model(mdp, o.schedules, model);
  write_schedule_props(mdp, props);
  EXPECT_EQ(test::read_file(r.files[0]), model.str());
  EXPECT_EQ(test::read_file(r.files[1]), props.str());
  EXPECT_TRUE(r.notes.empty());
}

TEST(ExportAll, SkipsTheDrawingOfALargeModelWithANoteButRefusesWhenAskedForIt) {
  TriangularMdp big(20, 10);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j <= i; ++j)
      big.state(big.decision_state(i, j)).choices = {
          test::make_choice(Action::off, {{big.coll(), 10}}, 0, 0, 0, 10)};
  for (int j = 0; j <= 20; ++j)
    big.state(big.decision_state(20, j)).choices = {test::make_choice(Action::end, {{big.free(), 10}}, 0, 0, 0, 10)};
  const std::string dir = test::temp_dir("big");
  const ExportResult r = export_all(big, dir);
  EXPECT_FALSE(fs::exists(dir + "/model.dot"));
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_THAT(r.notes[0], HasSubstr("model.dot not written: the MDP has 234 states"));
  EXPECT_THAT(r.notes[1], HasSubstr("model-sched.prism not written"));
  const std::string dir2 = test::temp_dir("big2");
  EXPECT_THAT([&] { export_all(big, dir2, ExportFormats::parse("prism,dot")); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("pass --force")));
  EXPECT_FALSE(fs::exists(dir2 + "/model.prism"));  // refused before writing anything
}

TEST(ExportAll, DurationObjectiveFromObjectiveNames) {
  EXPECT_TRUE(has_duration_objective({"E_energy", "P_targ", "P_coll", "E_duration"}));
  EXPECT_FALSE(has_duration_objective({"E_energy", "P_targ", "P_coll"}));
  Scenario sc;
  sc.model = RobotModel::linear2d;
  EXPECT_TRUE(scenario_has_duration_objective(sc));  // the default objectives of linear2d
  sc.objectives = {"E_energy", "P_targ"};
  EXPECT_FALSE(scenario_has_duration_objective(sc));
  sc.model = RobotModel::unicycle;
  sc.objectives.clear();
  EXPECT_FALSE(scenario_has_duration_objective(sc));
}

}  // namespace
}  // namespace tradeoff::exporters
