// CompiledMdp: topological renumbering of general MDPs and rejection of cyclic ones.
#include "solver/compiled_mdp.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test_mdps.h"

namespace tradeoff {
namespace {

using test::GeneralMdpBuilder;

TEST(CompiledMdp, OrdersAGeneralMdpTopologically) {
  // State ids deliberately out of order: 2 -> 0 -> 1 -> targ.
  GeneralMdpBuilder b;
  b.add_state();
  b.add_state();
  b.add_state();
  const StateId targ = b.add_absorbing(StateKind::targ);
  b.add_choice(0, Action::off, {{1, 1.0}}, 1.0);
  b.add_choice(1, Action::off, {{targ, 1.0}}, 2.0);
  b.add_choice(2, Action::off, {{0, 1.0}}, 4.0);
  const TriangularMdp mdp = b.build(2);
  CompiledMdp m(mdp);
  for (std::uint32_t c = 0; c < m.choice_count(); ++c)
    for (std::uint32_t t = m.trans_begin(c); t < m.trans_end(c); ++t)
      EXPECT_GT(m.trans_target(t), m.choice_state(c));
  EXPECT_EQ(m.state_of(m.initial()), 2u);
  const ObjectiveValues v = test::evaluate_choices(mdp, {0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(v.energy_j, 7.0);
  EXPECT_DOUBLE_EQ(v.p_targ, 1.0);
}

TEST(CompiledMdp, RejectsACycle) {
  GeneralMdpBuilder b;
  b.add_state();
  b.add_state();
  b.add_choice(0, Action::off, {{1, 1.0}});
  b.add_choice(1, Action::off, {{0, 0.5}, {1, 0.0}, {0, 0.5}});
  EXPECT_THROW(CompiledMdp{b.build()}, InputError);
}

TEST(CompiledMdp, RejectsPartialSelfLoopsAndCostlyAbsorption) {
  GeneralMdpBuilder b;
  b.add_state();
  const StateId targ = b.add_absorbing(StateKind::targ);
  b.add_choice(0, Action::off, {{0, 0.5}, {targ, 0.5}});
  EXPECT_THROW(CompiledMdp{b.build()}, InputError);
  GeneralMdpBuilder c;
  c.add_state();
  c.add_choice(0, Action::stay, {{0, 1.0}}, 1.0);
  EXPECT_THROW(CompiledMdp{c.build()}, InputError);
}

TEST(CompiledMdp, RejectsDistributionsNotSummingToOne) {
  GeneralMdpBuilder b;
  b.add_state();
  const StateId targ = b.add_absorbing(StateKind::targ);
  b.add_choice(0, Action::off, {{targ, 0.7}});
  EXPECT_THROW(CompiledMdp{b.build()}, InputError);
}

}  // namespace
}  // namespace tradeoff
