#include "sweep/design_plan.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <atomic>
#include <cstring>
#include <optional>
#include <thread>

#include "abstraction/scenario_loader.h"
#include "common/atomic_file.h"
#include "common/bounded_json.h"
#include "common/file_bytes.h"
#include "common/input_error.h"
#include "common/one_line_text.h"
#include "common/worker_threads.h"

namespace tradeoff::sweep {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path, const std::string& cited_as, int line) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(cited_as, line, "base", "the base scenario " + path + " is not a file");
  if (fs::file_size(path, ec) > kMaxScenarioBytes)
    throw InputError(cited_as, line, "base", "the base scenario " + path + " is larger than a scenario may be");
  return read_file_bytes(path);
}

// The node a dotted path names, or an undefined node.
YAML::Node lookup(const YAML::Node& root, const std::string& path) {
  YAML::Node n;
  n.reset(root);  // a handle on the same tree (a clone would lose the marks splice_target needs)
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node next = n[part];
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(next);
  }
  return n;
}

// A plain scalar of the base file that a setting replaces: its byte range in the file's text.
struct SpliceTarget {
  bool ok = false;
  std::size_t pos = 0, length = 0;
};

// Values that read the same spliced into any YAML context (block or flow) as where they came from.
bool splice_safe(const std::string& v) {
  if (v.empty()) return false;
  for (char c : v)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == '_')) return false;
  return true;
}

SpliceTarget splice_target(const YAML::Node& base, const std::string& text, const FieldSetting& s) {
  SpliceTarget t;
  const YAML::Node n = lookup(base, s.path);
  if (!n.IsDefined() || !n.IsScalar() || !splice_safe(s.value_yaml) || !splice_safe(n.Scalar())) return t;
  const int pos = n.Mark().pos;
  if (pos < 0) return t;
  const std::string& old = n.Scalar();
  // Only where the file spells the value exactly as its plain text (not quoted, not folded).
  if (text.compare(static_cast<std::size_t>(pos), old.size(), old) != 0) return t;
  const std::size_t after = static_cast<std::size_t>(pos) + old.size();
  if (after < text.size() && !std::strchr(" \t\r\n,]}#", text[after])) return t;
  t.ok = true;
  t.pos = static_cast<std::size_t>(pos);
  t.length = old.size();
  return t;
}

// The base text with every setting's value in place, or false if one of them cannot be spliced.
bool splice(const std::string& text, const std::vector<const FieldSetting*>& settings,
            const std::map<const FieldSetting*, SpliceTarget>& targets, std::string& out) {
  std::vector<std::pair<SpliceTarget, const FieldSetting*>> edits;
  for (const FieldSetting* s : settings) {
    const SpliceTarget& t = targets.at(s);
    if (!t.ok) return false;
    edits.emplace_back(t, s);
  }
  std::sort(edits.begin(), edits.end(), [](const auto& a, const auto& b) { return a.first.pos > b.first.pos; });
  for (std::size_t k = 1; k < edits.size(); ++k)
    if (edits[k].first.pos == edits[k - 1].first.pos) return false;  // one field set twice: the tree decides
  out = text;
  for (const auto& [t, s] : edits) out.replace(t.pos, t.length, s->value_yaml);
  if (!out.empty() && out.back() != '\n') out += '\n';
  return true;
}

struct Problem {
  const FieldSetting* setting = nullptr;  // the value that caused it, if one did
  InputError error;
};

// Sets `s` in `root`, creating the mappings on its path. In a list of named entries (the
// `localization_modules`) a part of the path names an entry: localization_modules.lidar.on_power_w.
// Returns false if the path runs into something that is neither.
bool apply(YAML::Node& root, const FieldSetting& s, std::string& why) {
  std::vector<std::string> parts;
  std::stringstream ss(s.path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node n;
  n.reset(root);
  std::string walked;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    if (n.IsSequence()) {
      YAML::Node entry;  // a default node is a defined null: `found` says whether it was set
      bool found = false;
      std::string names;
      for (const YAML::Node& e : n) {
        const YAML::Node name = e.IsMap() ? e["name"] : YAML::Node();
        if (!name.IsDefined() || !name.IsScalar()) continue;
        names += (names.empty() ? "" : ", ") + name.Scalar();
        if (name.Scalar() == parts[k] && !found) {
          entry.reset(e);
          found = true;
        }
      }
      if (!found) {
        why = walked + " has no entry named " + parts[k] + (names.empty() ? "" : " (it has " + names + ")");
        return false;
      }
      walked += "." + parts[k];
      n.reset(entry);
      continue;
    }
    walked += (walked.empty() ? "" : ".") + parts[k];
    YAML::Node next = n[parts[k]];
    if (next.IsDefined() && next.IsSequence()) {
      n.reset(next);
      continue;
    }
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      why = walked + " is not a mapping in the base scenario, so it has no field " + parts[k + 1];
      return false;
    }
    if (!next.IsDefined() || next.IsNull()) {
      n[parts[k]] = YAML::Node(YAML::NodeType::Map);
      next = n[parts[k]];
    }
    n.reset(next);
  }
  if (n.IsSequence()) {
    why = walked + " is a list; name one of its entries and the field, e.g. " + walked + ".NAME." + parts.back();
    return false;
  }
  try {
    n[parts.back()] = YAML::Load(s.value_yaml);
  } catch (const YAML::Exception& e) {
    why = "the value " + s.value_yaml + " is not YAML: " + e.msg;
    return false;
  }
  return true;
}

std::string describe_settings(const std::vector<std::pair<std::string, std::string>>& named) {
  std::string s;
  for (const auto& [name, value] : named) s += (s.empty() ? "" : ", ") + name + " = " + value;
  return s.empty() ? "the base scenario unchanged" : s;
}

// The line of the setting an error of the scenario loader is about (the longest path that is a
// prefix of the error's field, or that the field is a prefix of), or null.
const FieldSetting* culprit(const std::vector<const FieldSetting*>& settings, const std::string& field) {
  const FieldSetting* best = nullptr;
  for (const FieldSetting* s : settings) {
    const bool related = field == s->path || field.rfind(s->path + ".", 0) == 0 || s->path.rfind(field + ".", 0) == 0 ||
                         (field.rfind(s->path + "[", 0) == 0);
    if (related && (!best || s->path.size() > best->path.size())) best = s;
  }
  return best;
}

}  // namespace

std::vector<std::string> SweepPlan::run_arguments() const {
  std::vector<std::string> args = {"--runs", std::to_string(runs), "--tradeoff-p-targ", fmt::format("{}", tradeoff_p_targ)};
  if (!figures) args.push_back("--no-figures");
  return args;
}

const Design* SweepPlan::find(const std::string& id) const {
  for (const Design& d : designs)
    if (d.id == id) return &d;
  return nullptr;
}

SweepPlan plan_sweep(const SweepSpec& spec) {
  SweepPlan plan;
  plan.name = spec.name;
  plan.sweep_path = spec.path;
  plan.base_path = spec.base_path;
  plan.requirements = spec.requirements;
  plan.requirements_text = spec.requirements_text;
  plan.runs = spec.runs;
  plan.tradeoff_p_targ = spec.tradeoff_p_targ;
  plan.threads_per_design = spec.threads_per_design;
  plan.figures = spec.figures;

  const std::string base_text = read_file(spec.base_path, spec.path, spec.base_line);
  YAML::Node base;
  try {
    base = YAML::Load(base_text);
  } catch (const YAML::Exception& e) {
    throw InputError(spec.base_path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
  // The base must be a valid scenario by itself: its errors are its own, not the sweep's.
  load_scenario_text(base_text, spec.base_path);

  // Each design as the list of settings it applies (fixed first) and its parameter labels.
  struct Draft {
    std::string id;
    std::vector<const FieldSetting*> settings;
    std::vector<std::string> parameters;
  };
  std::vector<Draft> drafts;
  const std::size_t n = spec.design_count();
  drafts.reserve(n);
  const int id_width = static_cast<int>(std::to_string(n > 0 ? n : 1).size());
  if (!spec.axes.empty()) {
    for (const Axis& a : spec.axes) {
      plan.parameter_names.push_back(a.name);
      plan.parameter_numeric.push_back(a.numeric());
    }
    std::vector<std::size_t> digit(spec.axes.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      Draft d;
      d.id = fmt::format("d{:0{}}", i + 1, id_width);
      for (const FieldSetting& s : spec.fixed) d.settings.push_back(&s);
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const AxisValue& v = spec.axes[a].values[digit[a]];
        d.parameters.push_back(v.label);
        for (const FieldSetting& s : v.settings) d.settings.push_back(&s);
      }
      drafts.push_back(std::move(d));
      // The last axis varies fastest, as in a nested loop over the axes in file order.
      for (std::size_t a = spec.axes.size(); a-- > 0;) {
        if (++digit[a] < spec.axes[a].values.size()) break;
        digit[a] = 0;
      }
    }
  } else {
    std::map<std::string, std::size_t> column;
    for (const ExplicitDesign& e : spec.designs)
      for (const FieldSetting& s : e.settings)
        if (column.emplace(s.path, plan.parameter_names.size()).second) plan.parameter_names.push_back(s.path);
    // A field a design leaves alone shows the value it runs with: `set:`'s, else the base's.
    std::vector<std::string> base_values;
    for (const std::string& p : plan.parameter_names) {
      std::string value;
      const YAML::Node v = lookup(base, p);
      if (v.IsDefined()) value = v.IsScalar() ? v.Scalar() : YAML::Dump(v);
      for (const FieldSetting& f : spec.fixed)
        if (f.path == p) value = f.value_yaml;
      base_values.push_back(value);
    }
    std::map<std::string, std::size_t> ids;
    for (std::size_t i = 0; i < n; ++i) {
      const ExplicitDesign& e = spec.designs[i];
      Draft d;
      d.id = e.id.empty() ? fmt::format("d{:0{}}", i + 1, id_width) : e.id;
      if (!ids.emplace(d.id, i).second)
        throw InputError(spec.path, e.line, fmt::format("designs[{}]", i), "the id " + d.id + " is taken by another design");
      for (const FieldSetting& s : spec.fixed) d.settings.push_back(&s);
      d.parameters = base_values;
      for (const FieldSetting& s : e.settings) {
        d.settings.push_back(&s);
        d.parameters[column.at(s.path)] = s.value_yaml;
      }
      drafts.push_back(std::move(d));
    }
    plan.parameter_numeric.assign(plan.parameter_names.size(), true);
    for (const Draft& d : drafts)
      for (std::size_t p = 0; p < d.parameters.size(); ++p) {
        char* end = nullptr;
        std::strtod(d.parameters[p].c_str(), &end);
        if (d.parameters[p].empty() || end != d.parameters[p].c_str() + d.parameters[p].size())
          plan.parameter_numeric[p] = false;
      }
  }

  const std::string options = fmt::format("runs={} tradeoff_p_targ={} figures={}", spec.runs, spec.tradeoff_p_targ,
                                          spec.figures ? "true" : "false");
  std::vector<Problem> problems;
  std::vector<std::vector<std::string>> problem_designs;  // per problem, the designs it affects
  auto add_problem = [&](const FieldSetting* s, InputError e, const std::string& id) {
    for (std::size_t k = 0; k < problems.size(); ++k)
      if (problems[k].error.line() == e.line() && problems[k].error.problem() == e.problem() &&
          problems[k].error.field() == e.field()) {
        problem_designs[k].push_back(id);
        return;
      }
    problems.push_back({s, std::move(e)});
    problem_designs.push_back({id});
  };

  // Where each setting's value sits in the base file's text, if it replaces a plain scalar there:
  // such designs are the base text with values spliced in (its comments and layout kept, and no
  // YAML emitter), the rest are the base tree with the values set, emitted.
  std::map<const FieldSetting*, SpliceTarget> targets;
  for (const Draft& d : drafts)
    for (const FieldSetting* st : d.settings)
      if (!targets.count(st)) targets.emplace(st, splice_target(base, base_text, *st));

  struct Outcome {
    std::optional<Design> design;
    const FieldSetting* culprit = nullptr;
    std::optional<InputError> error;
  };
  std::vector<Outcome> outcomes(drafts.size());
  // The designs are independent: checked on every core, each thread with its own copy of the base
  // tree (yaml-cpp nodes are not safe to share between threads), merged in plan order.
  const unsigned threads = std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(), 8));
  std::atomic<std::size_t> next{0};
  auto worker = [&](unsigned) {
    const YAML::Node own_base = YAML::Load(base_text);
    for (std::size_t i = next++; i < drafts.size(); i = next++) {
      const Draft& d = drafts[i];
      Outcome& out = outcomes[i];
      std::vector<std::pair<std::string, std::string>> named;
      for (const FieldSetting* st : d.settings) named.emplace_back(st->path, st->value_yaml);
      // The design as a tree, checked by the scenario loader without writing and parsing its text
      // again (parsing would be half the time); its text is then the base's with the values
      // spliced in, or else the tree written out. Both read back as this tree.
      YAML::Node root = YAML::Clone(own_base);
      bool applied = true;
      for (const FieldSetting* st : d.settings) {
        std::string why;
        if (!apply(root, *st, why)) {
          out.culprit = st;
          out.error.emplace(spec.path, st->line, st->path, why);
          applied = false;
          break;
        }
      }
      if (!applied) continue;
      double cost = 1.0;
      try {
        const Scenario sc = load_scenario_tree(root, spec.path + " (design " + d.id + ")");
        cost = static_cast<double>(sc.particles) * static_cast<double>(sc.waypoints.size() + 1);
      } catch (const InputError& err) {
        out.culprit = culprit(d.settings, err.field());
        out.error.emplace(spec.path, out.culprit ? out.culprit->line : spec.base_line, err.field(), err.problem());
        continue;
      }
      std::string body;
      if (!splice(base_text, d.settings, targets, body)) {
        YAML::Emitter e;
        e << root;
        body = std::string(e.c_str()) + "\n";
      }
      Design design;
      design.id = d.id;
      design.index = i;
      design.parameters = d.parameters;
      design.cost = cost;
      design.scenario_yaml = fmt::format("# Design {} of the sweep {} (written by `tradeoff sweep`): {}\n# with {}.\n",
                                         d.id, one_line_text(spec.name), one_line_text(spec.base_path),
                                         one_line_text(describe_settings(named))) +
                             body;
      if (design.scenario_yaml.size() > kMaxScenarioBytes) {
        out.error.emplace(spec.path, spec.base_line, "", "the design's scenario is larger than 1 MiB, the most a scenario may be");
        continue;
      }
      // The header names the sweep and the base's path; renaming the sweep or giving its path
      // another way changes neither the scenario nor the results, so the key leaves it out.
      design.key = scenario_fingerprint(body + "\n" + options);
      out.design = std::move(design);
    }
  };
  run_worker_threads(threads, worker, [&] { next = drafts.size(); });
  plan.designs.reserve(drafts.size());
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    if (outcomes[i].error) add_problem(outcomes[i].culprit, *outcomes[i].error, drafts[i].id);
    if (outcomes[i].design) plan.designs.push_back(std::move(*outcomes[i].design));
  }
  if (!problems.empty()) {
    auto designs_text = [](const std::vector<std::string>& ids) {
      std::string s = ids.size() == 1 ? "design " : "designs ";
      for (std::size_t k = 0; k < ids.size() && k < 5; ++k) s += (k ? ", " : "") + ids[k];
      if (ids.size() > 5) s += fmt::format(" and {} more", ids.size() - 5);
      return s;
    };
    const InputError& first = problems[0].error;
    std::string problem = designs_text(problem_designs[0]) + ": " + first.problem();
    for (std::size_t k = 1; k < problems.size() && k < 10; ++k)
      problem += "\n  also " + std::string(problems[k].error.what()) + " (" +
                 designs_text(problem_designs[k]) + ")";
    if (problems.size() > 10) problem += fmt::format("\n  and {} more problems", problems.size() - 10);
    throw InputError(first.file(), first.line(), first.field(), problem);
  }
  return plan;
}

std::string planned_scenario_path(const std::string& out_dir, const Design& d) {
  return (fs::path(out_dir) / "plan" / (d.id + ".yaml")).string();
}

void write_plan(const SweepPlan& plan, const std::string& out_dir) {
  fs::create_directories(fs::path(out_dir) / "plan");
  nlohmann::ordered_json j;
  j["format"] = "tradeoff-sweep-plan";
  j["version"] = 1;
  j["name"] = plan.name;
  j["sweep"] = plan.sweep_path;
  j["base"] = plan.base_path;
  j["requirements"] = plan.requirements_text;
  j["runs"] = plan.runs;
  j["tradeoff_p_targ"] = plan.tradeoff_p_targ;
  j["threads_per_design"] = plan.threads_per_design;
  j["figures"] = plan.figures;
  j["parameters"] = plan.parameter_names;
  j["parameter_numeric"] = plan.parameter_numeric;
  auto& designs = j["designs"] = nlohmann::ordered_json::array();
  for (const Design& d : plan.designs) {
    designs.push_back({{"id", d.id}, {"parameters", d.parameters}, {"key", d.key}});
    const std::string path = planned_scenario_path(out_dir, d);
    // Unchanged files are not rewritten: resuming a large sweep touches only what changed.
    std::error_code ec;
    if (fs::file_size(path, ec) == d.scenario_yaml.size() && !ec) {
      std::ifstream in(path, std::ios::binary);
      std::string have(d.scenario_yaml.size(), '\0');
      if (in.read(have.data(), static_cast<std::streamsize>(have.size())) && have == d.scenario_yaml) continue;
    }
    write_file_atomically(path, d.scenario_yaml);
  }
  write_file_atomically((fs::path(out_dir) / kPlanFile).string(), j.dump(1) + "\n");
}

SweepPlan read_plan(const std::string& out_dir) {
  const std::string path = (fs::path(out_dir) / kPlanFile).string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path, 0, "", "not found: " + out_dir + " is not the output of `tradeoff sweep SWEEP.yaml -o OUT`");
  std::ifstream in(path, std::ios::binary);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    if (j.at("format") != "tradeoff-sweep-plan" || j.at("version") != 1)
      throw InputError(path, 0, "format", "not a sweep plan of this version of tradeoff");
    SweepPlan plan;
    plan.name = j.at("name").get<std::string>();
    plan.sweep_path = j.at("sweep").get<std::string>();
    plan.base_path = j.at("base").get<std::string>();
    plan.requirements_text = j.at("requirements").get<std::string>();
    if (!plan.requirements_text.empty())
      plan.requirements = parse_constraints(plan.requirements_text, path, "requirements");
    // Integers range-checked at full width: a threads_per_design of 2^32 + 2 is not 2.
    plan.runs = json_integer<std::uint64_t>(j.at("runs"), path, "runs", 1);
    plan.tradeoff_p_targ = j.at("tradeoff_p_targ").get<double>();
    plan.threads_per_design = json_integer<unsigned>(j.at("threads_per_design"), path, "threads_per_design", 1, 1024);
    plan.figures = j.at("figures").get<bool>();
    plan.parameter_names = j.at("parameters").get<std::vector<std::string>>();
    plan.parameter_numeric = j.at("parameter_numeric").get<std::vector<bool>>();
    std::size_t index = 0;
    for (const auto& d : j.at("designs")) {
      Design design;
      design.id = d.at("id").get<std::string>();
      design.index = index++;
      design.parameters = d.at("parameters").get<std::vector<std::string>>();
      design.key = d.at("key").get<std::string>();
      if (design.parameters.size() != plan.parameter_names.size() || design.id.empty() ||
          design.id.find('/') != std::string::npos || design.id.front() == '.')
        throw InputError(path, 0, "designs", "design " + design.id + " is malformed");
      plan.designs.push_back(std::move(design));
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, "", std::string("not a valid sweep plan: ") + e.what());
  }
}

}  // namespace tradeoff::sweep
