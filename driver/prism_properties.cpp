#include "driver/prism_properties.h"

#include <fmt/format.h>

#include "common/input_error.h"

namespace tradeoff {
namespace {

// Shortest text that reads back as the same double (0.9957, not 0.99570000000000003).
std::string bound(double value) { return fmt::format("{}", value); }

std::string reward(Objective o) { return fmt::format("R{{\"{}\"}}", reward_structure(o)); }

std::string constraint(const Constraint& c) {
  return fmt::format("{}{}{} [ C ]", reward(c.objective),
                     c.relation == Relation::at_least ? ">=" : "<=", bound(c.bound));
}

std::string optimum(Objective o, bool maximize) {
  return fmt::format("{}{}=? [ C ]", reward(o), maximize ? "max" : "min");
}

}  // namespace

const char* reward_structure(Objective o) {
  switch (o) {
    case Objective::p_targ: return "targ_r";
    case Objective::p_coll: return "coll_r";
    case Objective::e_energy: return "energy";
    case Objective::e_energy_loc: return "energy_loc";
    case Objective::e_duration: return "duration";
  }
  return "?";
}

std::string games_pareto_property(const std::vector<Objective>& objectives,
                                  const std::string& player) {
  std::string body;
  for (Objective o : objectives) {
    if (!body.empty()) body += " & ";
    body += fmt::format("{}{}0 [ C ]", reward(o), is_maximized(o) ? ">=" : "<=");
  }
  return fmt::format("<<{}>> ({})", player, body);
}

std::string multi_query_property(const Query& query) {
  std::vector<std::string> parts;
  if (query.optimize) parts.push_back(optimum(*query.optimize, query.maximize));
  for (const Constraint& c : query.constraints) parts.push_back(constraint(c));
  if (parts.empty()) {
    throw InputError("command line", 0, "query", "nothing to optimize and no constraint");
  }
  std::string joined;
  for (const auto& p : parts) joined += (joined.empty() ? "" : ", ") + p;
  return "multi(" + joined + ")";
}

std::string pareto_curve_property(Objective first, Objective second) {
  return fmt::format("multi({}, {})", optimum(first, is_maximized(first)),
                     optimum(second, is_maximized(second)));
}

}  // namespace tradeoff
