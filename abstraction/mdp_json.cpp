#include "abstraction/mdp_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "abstraction/window_gap.h"
#include "common/atomic_file.h"
#include "common/bounded_json.h"
#include "common/input_error.h"

namespace tradeoff {
namespace {

// The most waypoints an mdp.json may declare (a scenario has at most 2000).
constexpr int kMaxMdpWaypoints = 100000;
// The most localization modules it may name.
constexpr std::size_t kMaxMdpModules = 64;

using nlohmann::ordered_json;

const char* kind_name(StateKind k) {
  switch (k) {
    case StateKind::decision: return "decision";
    case StateKind::coll: return "coll";
    case StateKind::targ: return "targ";
    case StateKind::free: return "free";
  }
  return "?";
}

// Doubles are written with 17 significant digits so that reading them back is exact.
ordered_json choice_json(const TriangularMdp& mdp, const Choice& c, bool triangular) {
  ordered_json j;
  j["action"] = mdp.action_label(c);
  j["energy_j"] = c.energy_j;
  j["energy_loc_j"] = c.energy_loc_j;
  j["duration_s"] = c.duration_s;
  ordered_json tr = ordered_json::array();
  for (const Transition& t : c.transitions) {
    if (triangular)
      tr.push_back({t.target, t.count});
    else
      tr.push_back({t.target, t.probability});
  }
  j["transitions"] = std::move(tr);
  if (c.pruned > 0) j["pruned"] = c.pruned;
  if (c.spread) {
    ordered_json means = ordered_json::array();
    for (const auto& m : c.spread->outcome_mean) means.push_back({m[0], m[1], m[2]});
    const auto& sd = c.spread->within_sd;
    const auto& range = c.spread->range;
    j["spread"] = {{"outcome_mean", std::move(means)},
                   {"within_sd", {sd[0], sd[1], sd[2]}},
                   {"range", {range[0], range[1], range[2]}}};
  }
  return j;
}

// The three rewards in the order RewardSpread keeps them.
constexpr const char* kRewardNames[3] = {"energy_j", "energy_loc_j", "duration_s"};

struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(source, 0, field, problem);
  }
  const ordered_json& get(const ordered_json& obj, const char* key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(path + "." + key, "missing");
    return *it;
  }
  double number(const ordered_json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number");
    double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "expected a finite number");
    return d;
  }
  // Every integer is range-checked at the JSON number's full width before it is narrowed.
  std::uint64_t unsigned_int(const ordered_json& v, const std::string& path) const {
    return json_integer<std::uint64_t>(v, source, path);
  }
  std::int64_t integer(const ordered_json& v, const std::string& path) const {
    return json_integer<std::int64_t>(v, source, path);
  }
  // A waypoint index i or j: -1 (the absorbing states) to the most waypoints a file may have.
  int index(const ordered_json& v, const std::string& path) const {
    return json_integer<int>(v, source, path, -1, kMaxMdpWaypoints);
  }
  std::string string(const ordered_json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string");
    return v.get<std::string>();
  }
};

// A choice's "spread": one [energy_j, energy_loc_j, duration_s] mean per transition, whose
// average over the transitions is the choice's reward, and the within-outcome deviations.
RewardSpread read_spread(const Reader& r, const ordered_json& js, const Choice& ch, const std::string& path) {
  auto triple = [&](const ordered_json& v, const std::string& p) {
    if (!v.is_array() || v.size() != 3) r.fail(p, "expected [energy_j, energy_loc_j, duration_s]");
    std::array<double, 3> t{};
    for (int k = 0; k < 3; ++k) {
      t[k] = r.number(v[k], p + "[" + std::to_string(k) + "]");
      if (t[k] < 0) r.fail(p + "[" + std::to_string(k) + "]", "expected a value >= 0");
    }
    return t;
  };
  RewardSpread spread;
  const auto& means = r.get(js, "outcome_mean", path);
  if (!means.is_array() || means.size() != ch.transitions.size())
    r.fail(path + ".outcome_mean", "expected one [energy_j, energy_loc_j, duration_s] per transition (" +
                                       std::to_string(ch.transitions.size()) + ")");
  for (std::size_t t = 0; t < means.size(); ++t)
    spread.outcome_mean.push_back(triple(means[t], path + ".outcome_mean[" + std::to_string(t) + "]"));
  spread.within_sd = triple(r.get(js, "within_sd", path), path + ".within_sd");
  spread.range = triple(r.get(js, "range", path), path + ".range");
  const std::array<double, 3> reward = choice_rewards(ch);
  for (std::size_t k = 0; k < 3; ++k) {
    double mean = 0.0;
    for (std::size_t t = 0; t < ch.transitions.size(); ++t) mean += ch.transitions[t].probability * spread.outcome_mean[t][k];
    if (std::abs(mean - reward[k]) > 1e-9 * (1.0 + std::abs(reward[k])))
      r.fail(path + ".outcome_mean", std::string("the outcomes' means average to ") + std::to_string(mean) +
                                         ", not to " + kRewardNames[k] + " = " + std::to_string(reward[k]));
    for (std::size_t t = 0; t < ch.transitions.size(); ++t)
      if (spread.outcome_mean[t][k] > spread.range[k] * (1 + 1e-12))
        r.fail(path + ".range", std::string("the largest ") + kRewardNames[k] + " a particle can accrue (" +
                                    std::to_string(spread.range[k]) + ") is below an outcome's mean");
  }
  return spread;
}

}  // namespace

void write_mdp_json(const TriangularMdp& mdp, std::ostream& out) {
  ordered_json root;
  root["format"] = "tradeoff-mdp";
  const MdpProvenance& p = mdp.provenance();
  // Version 3 marks a bounded MDP (states not built, pruned mass), which a version-2 reader would
  // take for a full one; an unbounded MDP stays version 2, byte for byte.
  const bool bounded = p.window != "full";
  root["version"] = bounded ? 3 : 2;
  root["provenance"] = {{"scenario_name", p.scenario_name},
                        {"scenario_hash", p.scenario_hash},
                        {"seed", p.seed},
                        {"tool_version", p.tool_version},
                        {"law_duration_s", p.law_duration_s},
                        {"timeouts", p.timeouts}};
  if (bounded) {
    root["provenance"]["window"] = p.window;
    if (p.window == "auto") root["provenance"]["window_epsilon"] = p.window_epsilon;
    // Derived from the pruned counts, for the reader of the file; read back, it is recomputed.
    root["provenance"]["built_states"] = built_state_count(mdp) - 3;
    root["provenance"]["worst_gap"] = worst_case_pruned_mass(mdp);
  }
  root["waypoints"] = mdp.waypoints();
  root["particles"] = mdp.particles();
  // Written only with two or more modules, so that a one-module file stays as it was.
  const bool modular = mdp.modules() >= 2;
  if (modular) root["modules"] = mdp.module_names();
  root["initial"] = mdp.initial();
  ordered_json states = ordered_json::array();
  for (StateId s = 0; s < mdp.state_count(); ++s) {
    const MdpState& st = mdp.state(s);
    ordered_json js;
    js["id"] = s;
    js["kind"] = kind_name(st.kind);
    js["i"] = st.i;
    js["j"] = st.j;
    if (modular && st.kind == StateKind::decision) js["m"] = st.m;
    js["reached"] = st.reached;
    if (!st.built) js["built"] = false;
    ordered_json cs = ordered_json::array();
    for (const Choice& c : st.choices) cs.push_back(choice_json(mdp, c, mdp.is_triangular()));
    js["choices"] = std::move(cs);
    states.push_back(std::move(js));
  }
  root["states"] = std::move(states);
  out << root.dump(1) << '\n';
}

void write_mdp_json(const TriangularMdp& mdp, const std::string& path) {
  AtomicFile f(path);
  write_mdp_json(mdp, f.stream());
  f.commit();
}

TriangularMdp read_mdp_json(std::istream& in, const std::string& source) {
  Reader r{source};
  const ordered_json root = parse_bounded_json<ordered_json>(in, source);
  if (!root.is_object()) r.fail("(root)", "expected a JSON object");
  if (r.string(r.get(root, "format", "(root)"), "format") != "tradeoff-mdp")
    r.fail("format", "expected \"tradeoff-mdp\"");
  // Version 1 is version 2 without the rewards' spread.
  const std::int64_t version = r.integer(r.get(root, "version", "(root)"), "version");
  // Version 3 adds the bounded window: "built", "pruned" and the provenance's window.
  if (version < 1 || version > 3) r.fail("version", "expected 1, 2 or 3 (the versions this tool reads)");
  const std::int64_t n = r.integer(r.get(root, "waypoints", "(root)"), "waypoints");
  const auto& jstates = r.get(root, "states", "(root)");
  if (!jstates.is_array()) r.fail("states", "expected an array");

  auto parse_kind = [&](const std::string& k, const std::string& path) {
    if (k == "decision") return StateKind::decision;
    if (k == "coll") return StateKind::coll;
    if (k == "targ") return StateKind::targ;
    if (k == "free") return StateKind::free;
    r.fail(path, "expected one of decision, coll, targ, free; got \"" + k + "\"");
  };

  std::vector<MdpState> states(jstates.size());
  std::uint64_t particles = 0;
  // The layout of a triangular MDP, which names its modules and actions; empty for a general one.
  TriangularMdp layout;
  if (n >= 0) {
    if (n < 1 || n > kMaxMdpWaypoints) r.fail("waypoints", "expected 1..100000 (or -1 for a general MDP)");
    particles = r.unsigned_int(r.get(root, "particles", "(root)"), "particles");
    if (particles == 0) r.fail("particles", "expected a positive integer");
    std::vector<std::string> modules;
    if (root.contains("modules")) {
      const auto& jm = root["modules"];
      if (!jm.is_array() || jm.size() < 2 || jm.size() > kMaxMdpModules)
        r.fail("modules", "expected the names of 2 to " + std::to_string(kMaxMdpModules) +
                              " localization modules (a one-module MDP has no \"modules\")");
      for (std::size_t k = 0; k < jm.size(); ++k) {
        const std::string path = "modules[" + std::to_string(k) + "]";
        std::string name = r.string(jm[k], path);
        if (!is_module_name(name))
          r.fail(path, "expected an identifier (a letter, then letters, digits or _); got \"" + name + "\"");
        if (std::find(modules.begin(), modules.end(), name) != modules.end())
          r.fail(path, "the module name \"" + name + "\" appears twice");
        modules.push_back(std::move(name));
      }
    }
    const std::size_t k = modules.empty() ? 1 : modules.size();
    const auto nn = static_cast<std::size_t>(n);
    const std::size_t expected = (nn + 1) + k * (nn + 1) * nn / 2 + 3;
    if (jstates.size() != expected)
      r.fail("states", "expected " + std::to_string(expected) + " states for " + std::to_string(n) + " waypoints" +
                           (k > 1 ? " and " + std::to_string(k) + " modules" : std::string()) + ", found " +
                           std::to_string(jstates.size()));
    layout = TriangularMdp(static_cast<int>(n), particles, std::move(modules));
  } else if (n != -1) {
    r.fail("waypoints", "expected a positive count, or -1 for a general MDP");
  }
  for (std::size_t s = 0; s < jstates.size(); ++s) {
    const std::string path = "states[" + std::to_string(s) + "]";
    const auto& js = jstates[s];
    MdpState& st = states[s];
    if (r.unsigned_int(r.get(js, "id", path), path + ".id") != s)
      r.fail(path + ".id", "expected " + std::to_string(s) + " (states are listed in id order)");
    st.kind = parse_kind(r.string(r.get(js, "kind", path), path + ".kind"), path + ".kind");
    st.i = r.index(r.get(js, "i", path), path + ".i");
    st.j = r.index(r.get(js, "j", path), path + ".j");
    if (js.contains("m")) {
      if (n < 0 || layout.modules() < 2) r.fail(path + ".m", "expected a module index only in an MDP with \"modules\"");
      st.m = json_integer<int>(js["m"], source, path + ".m", 0, layout.modules() - 1);
    }
    st.reached = r.unsigned_int(r.get(js, "reached", path), path + ".reached");
    if (n >= 0 && st.reached > particles)
      r.fail(path + ".reached", "expected at most the particle count " + std::to_string(particles) + ", got " +
                                    std::to_string(st.reached));
    if (version >= 3 && js.contains("built")) {
      if (!js["built"].is_boolean()) r.fail(path + ".built", "expected true or false");
      st.built = js["built"].get<bool>();
    }
    const auto& jc = r.get(js, "choices", path);
    if (!jc.is_array()) r.fail(path + ".choices", "expected an array");
    for (std::size_t c = 0; c < jc.size(); ++c) {
      const std::string cpath = path + ".choices[" + std::to_string(c) + "]";
      Choice ch;
      const std::string an = r.string(r.get(jc[c], "action", cpath), cpath + ".action");
      if (n >= 0 && layout.modules() >= 2) {
        const auto a = layout.parse_action_label(an);
        if (!a) {
          std::string names;
          for (const std::string& mn : layout.module_names()) names += (names.empty() ? "" : ", ") + mn;
          r.fail(cpath + ".action", "expected on:M, off, sbo:M, end or stay with M one of the modules (" + names +
                                        "); got \"" + an + "\"");
        }
        ch.action = a->first;
        ch.module = a->second;
      } else {
        auto a = action_from_name(an);
        if (!a) r.fail(cpath + ".action", "expected on, off, sbo, end or stay; got \"" + an + "\"");
        ch.action = *a;
      }
      ch.energy_j = r.number(r.get(jc[c], "energy_j", cpath), cpath + ".energy_j");
      ch.energy_loc_j = r.number(r.get(jc[c], "energy_loc_j", cpath), cpath + ".energy_loc_j");
      ch.duration_s = r.number(r.get(jc[c], "duration_s", cpath), cpath + ".duration_s");
      const auto& jt = r.get(jc[c], "transitions", cpath);
      if (!jt.is_array() || jt.empty()) r.fail(cpath + ".transitions", "expected a non-empty array");
      for (std::size_t t = 0; t < jt.size(); ++t) {
        const std::string tpath = cpath + ".transitions[" + std::to_string(t) + "]";
        if (!jt[t].is_array() || jt[t].size() != 2) r.fail(tpath, "expected [target, count]");
        Transition tr{};
        const std::uint64_t target = r.unsigned_int(jt[t][0], tpath + "[0]");
        if (target >= jstates.size()) r.fail(tpath + "[0]", "target state " + std::to_string(target) + " does not exist");
        tr.target = static_cast<StateId>(target);
        if (n >= 0) {
          tr.count = r.unsigned_int(jt[t][1], tpath + "[1]");
          if (tr.count > particles) r.fail(tpath + "[1]", "count exceeds the particle count");
          tr.probability = static_cast<double>(tr.count) / static_cast<double>(particles);
        } else {
          tr.count = 0;
          tr.probability = r.number(jt[t][1], tpath + "[1]");
          if (tr.probability < 0 || tr.probability > 1) r.fail(tpath + "[1]", "expected a probability in [0, 1]");
        }
        ch.transitions.push_back(tr);
      }
      if (version >= 3 && jc[c].contains("pruned")) {
        ch.pruned = r.unsigned_int(jc[c]["pruned"], cpath + ".pruned");
        if (n < 0) r.fail(cpath + ".pruned", "expected pruned particles only in a triangular MDP");
      }
      // Every particle of s_0^0 leaves by its first choice: its counts (and pruned ones) add up to
      // the particle count, which is checked here, by name, before anything is derived from it.
      if (n >= 0 && s == 0 && c == 0) {
        std::uint64_t total = ch.pruned;
        for (const Transition& t : ch.transitions) total += t.count;
        if (total != particles)
          r.fail("particles", "the counts of " + cpath + " sum to " + std::to_string(total) +
                                  ", not to the particle count " + std::to_string(particles) +
                                  "; expected the particle count the abstraction used");
      }
      if (version >= 2 && jc[c].contains("spread")) ch.spread = read_spread(r, jc[c]["spread"], ch, cpath + ".spread");
      st.choices.push_back(std::move(ch));
    }
  }

  TriangularMdp mdp;
  if (n >= 0) {
    mdp = std::move(layout);
    // Written for every MDP, read for a general one; here it must be the layout's.
    if (root.contains("initial") && r.unsigned_int(root["initial"], "initial") != mdp.initial())
      r.fail("initial", "expected " + std::to_string(mdp.initial()) + ", the initial state of the triangular layout");
    for (std::size_t s = 0; s < states.size(); ++s) {
      const MdpState& want = mdp.state(static_cast<StateId>(s));
      if (want.kind != states[s].kind || want.i != states[s].i || want.j != states[s].j || want.m != states[s].m)
        r.fail("states[" + std::to_string(s) + "]",
               std::string(mdp.modules() >= 2 ? "kind/i/j/m" : "kind/i/j") + " do not match the triangular layout");
      mdp.state(static_cast<StateId>(s)) = std::move(states[s]);
    }
  } else {
    const std::uint64_t init = r.unsigned_int(r.get(root, "initial", "(root)"), "initial");
    if (init >= states.size()) r.fail("initial", "no such state");
    mdp = TriangularMdp::general(std::move(states), static_cast<StateId>(init));
  }
  if (root.contains("provenance")) {
    const auto& jp = root["provenance"];
    MdpProvenance& p = mdp.provenance();
    if (jp.contains("scenario_name")) p.scenario_name = r.string(jp["scenario_name"], "provenance.scenario_name");
    if (jp.contains("scenario_hash")) p.scenario_hash = r.string(jp["scenario_hash"], "provenance.scenario_hash");
    if (jp.contains("seed")) p.seed = r.unsigned_int(jp["seed"], "provenance.seed");
    if (jp.contains("tool_version")) p.tool_version = r.string(jp["tool_version"], "provenance.tool_version");
    if (jp.contains("timeouts")) p.timeouts = r.unsigned_int(jp["timeouts"], "provenance.timeouts");
    if (version >= 3 && jp.contains("window")) {
      p.window = r.string(jp["window"], "provenance.window");
      if (p.window != "full" && p.window != "auto" &&
          (p.window.empty() || p.window.size() > 6 || p.window.find_first_not_of("0123456789") != std::string::npos))
        r.fail("provenance.window", "expected full, auto or a positive integer; got \"" + p.window + "\"");
    }
    if (version >= 3 && jp.contains("window_epsilon"))
      p.window_epsilon = r.number(jp["window_epsilon"], "provenance.window_epsilon");
    if (jp.contains("law_duration_s")) {
      const auto& ld = jp["law_duration_s"];
      if (!ld.is_array()) r.fail("provenance.law_duration_s", "expected an array");
      for (std::size_t k = 0; k < ld.size(); ++k)
        p.law_duration_s.push_back(r.number(ld[k], "provenance.law_duration_s[" + std::to_string(k) + "]"));
    }
  }
  const std::string problem = mdp.check();
  if (!problem.empty()) r.fail("states", problem);
  if (const auto d = mdp.structure_defect()) {
    std::string path = "states[" + std::to_string(d->state) + "]";
    if (d->choice >= 0) path += ".choices[" + std::to_string(d->choice) + "]";
    if (d->transition >= 0) path += ".transitions[" + std::to_string(d->transition) + "]";
    r.fail(path, d->problem);
  }
  return mdp;
}

TriangularMdp read_mdp_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the MDP file (does it exist?)");
  return read_mdp_json(in, path);
}

TriangularMdp read_mdp_json(const std::string& path, std::size_t max_memory_bytes) {
  check_json_file_memory(path, max_memory_bytes);
  return read_mdp_json(path);
}

}  // namespace tradeoff
