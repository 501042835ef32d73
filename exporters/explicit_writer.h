// Writes the MDP in PRISM's explicit format, exactly as PRISM's own -exportmodel does (see
// docs/exporters.md): model.tra (with action labels), model.sta, model.lab (init, deadlock,
// coll, targ, free) and one model-<reward>.trew per reward structure. The files carry the MDP
// exactly (no SINK state): absorbing states keep their `stay` self-loops.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "abstraction/triangular_mdp.h"

namespace tradeoff::exporters {

// The reward structures written as .trew files, by name.
enum class RewardKind { energy, energy_loc, duration };
const char* reward_name(RewardKind r);
double reward_value(const Choice& c, RewardKind r);
inline constexpr RewardKind kAllRewards[] = {RewardKind::energy, RewardKind::energy_loc,
                                             RewardKind::duration};

void write_explicit_tra(const TriangularMdp& mdp, std::ostream& out);
void write_explicit_sta(const TriangularMdp& mdp, std::ostream& out);
void write_explicit_lab(const TriangularMdp& mdp, std::ostream& out);
void write_explicit_trew(const TriangularMdp& mdp, RewardKind reward, std::ostream& out);

// Writes <prefix>.tra, .sta, .lab and <prefix>-<reward>.trew atomically; returns the paths.
std::vector<std::string> write_explicit_files(const TriangularMdp& mdp, const std::string& prefix);

}  // namespace tradeoff::exporters
