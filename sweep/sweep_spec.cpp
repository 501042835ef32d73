#include "sweep/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>

#include "common/file_bytes.h"
#include "common/input_error.h"

namespace tradeoff::sweep {
namespace {

namespace fs = std::filesystem;

int line_of(const YAML::Node& n) { return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// A value as one line of YAML flow text, as it goes into the resolved scenario: quoted where the
// sweep file quoted it or where it would otherwise read differently ("robot #1", "[x").
std::string flow_text(const YAML::Node& n) {
  if (n.IsScalar() && n.Tag() != "!") return n.Scalar();  // plain: as written
  YAML::Emitter e;
  if (n.IsScalar()) e.SetStringFormat(YAML::DoubleQuoted);
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

class SpecLoader {
 public:
  SpecLoader(std::string source, std::string base_dir) : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& problem) const {
    throw InputError(source_, line_of(n), field, problem);
  }

  SweepSpec load(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "", "expected a sweep file: a mapping with base, axes or designs, requirements");
    static const std::set<std::string> allowed = {"name", "base", "set", "axes", "designs", "requirements", "run"};
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key))
        fail(kv.first, key, "unknown key; expected one of: name, base, set, axes, designs, requirements, run");
    }
    SweepSpec spec;
    spec.path = source_;
    spec.name = root["name"] ? scalar(root["name"], "name") : fs::path(source_).stem().string();
    bool name_ok = !spec.name.empty() && spec.name.size() <= 100;
    for (char c : spec.name) name_ok = name_ok && static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
    if (!name_ok) fail(root["name"], "name", "expected a name on one line, at most 100 characters");
    const YAML::Node base = root["base"];
    if (!base || base.IsNull()) fail(root, "base", "missing (required): the base scenario's path, relative to this file");
    const std::string base_text = scalar(base, "base");
    spec.base_path = (fs::path(base_text).is_absolute() ? fs::path(base_text) : fs::path(base_dir_) / base_text)
                         .lexically_normal()
                         .string();
    spec.base_line = line_of(base);
    if (root["set"]) spec.fixed = settings(root["set"], "set", {});
    const bool has_axes = root["axes"].IsDefined(), has_designs = root["designs"].IsDefined();
    if (has_axes == has_designs)
      fail(root, has_axes ? "designs" : "axes", "give exactly one of `axes` (a full factorial) and `designs` (a list)");
    if (has_axes) load_axes(root["axes"], spec);
    if (has_designs) load_designs(root["designs"], spec);
    if (root["requirements"]) load_requirements(root["requirements"], spec);
    if (root["run"]) load_run(root["run"], spec);
    return spec;
  }

 private:
  std::string scalar(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a single value");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& field) const {
    const std::string s = scalar(n, field);
    if (!is_number(s)) fail(n, field, "expected a number, got \"" + s + "\"");
    const double v = std::strtod(s.c_str(), nullptr);
    if (!std::isfinite(v)) fail(n, field, "expected a finite number");
    return v;
  }

  void check_path(const YAML::Node& key_node, const std::string& path) const {
    bool ok = !path.empty() && path.front() != '.' && path.back() != '.' && path.find("..") == std::string::npos;
    for (char c : path) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.');
    if (!ok) fail(key_node, path, "expected a scenario field's dotted path, e.g. localization_module.on_power_w");
  }

  // A mapping of field path -> value (`set:`, a variant, a design). Keys in `skip` are not fields.
  std::vector<FieldSetting> settings(const YAML::Node& map, const std::string& field,
                                     const std::set<std::string>& skip) const {
    if (!map.IsMap()) fail(map, field, "expected a mapping of scenario field paths to values");
    std::vector<FieldSetting> out;
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string path = kv.first.as<std::string>();
      if (skip.count(path)) continue;
      check_path(kv.first, path);
      if (!seen.insert(path).second) fail(kv.first, path, "given twice");
      if (!kv.second.IsDefined() || kv.second.IsNull()) fail(kv.first, path, "expected a value");
      out.push_back({path, flow_text(kv.second), line_of(kv.first)});
    }
    return out;
  }

  void load_axes(const YAML::Node& axes, SweepSpec& spec) const {
    if (!axes.IsMap() || axes.size() == 0)
      fail(axes, "axes", "expected a mapping: a field path (or a variant axis's name) to its values");
    std::set<std::string> fields_seen;
    for (const auto& kv : axes) {
      Axis axis;
      axis.name = kv.first.as<std::string>();
      axis.line = line_of(kv.first);
      const YAML::Node v = kv.second;
      const std::string field = "axes." + axis.name;
      const bool is_range = v.IsMap() && v["from"] && v["to"] && v["step"];
      if (v.IsMap() && !is_range && (v["from"] || v["to"] || v["step"]) &&
          (!v["from"] || v["from"].IsScalar()) && (!v["to"] || v["to"].IsScalar()) && (!v["step"] || v["step"].IsScalar()))
        fail(v, field, "a range needs all of from, to and step");
      if (v.IsSequence() || is_range) {
        check_path(kv.first, axis.name);
        if (is_range) {
          if (v.size() != 3) fail(v, field, "a range has exactly the keys from, to and step");
          const double from = number(v["from"], field + ".from"), to = number(v["to"], field + ".to");
          const double step = number(v["step"], field + ".step");
          if (!(step > 0)) fail(v["step"], field + ".step", "expected a step > 0");
          if (to < from) fail(v["to"], field + ".to", "expected to >= from");
          const double count = std::floor((to - from) / step + 1e-9) + 1;
          if (count > static_cast<double>(kMaxSweepDesigns))
            fail(v, field, fmt::format("{} values; at most {}", count, kMaxSweepDesigns));
          for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
            const std::string text = fmt::format("{:.12g}", from + static_cast<double>(k) * step);
            axis.values.push_back({text, {{axis.name, text, line_of(v)}}, line_of(v)});
          }
        } else {
          if (v.size() == 0) fail(v, field, "expected at least one value");
          for (const YAML::Node& item : v) {
            if (item.IsNull()) fail(item, field, "expected a value");
            const std::string text = flow_text(item);
            axis.values.push_back({item.IsScalar() ? item.Scalar() : text, {{axis.name, text, line_of(item)}}, line_of(item)});
          }
        }
      } else if (v.IsMap()) {
        axis.is_field = false;
        if (v.size() == 0) fail(v, field, "expected at least one named variant");
        for (const auto& variant : v) {
          const std::string label = variant.first.as<std::string>();
          AxisValue value{label, settings(variant.second, field + "." + label, {}), line_of(variant.first)};
          if (value.settings.empty()) fail(variant.second, field + "." + label, "a variant sets at least one field");
          axis.values.push_back(std::move(value));
        }
      } else {
        fail(v, field, "expected a list of values, a range {from, to, step} or named variants {NAME: {field: value}}");
      }
      std::set<std::string> labels;
      for (const AxisValue& av : axis.values)
        if (!labels.insert(av.label).second) fail(kv.second, field, "the value \"" + av.label + "\" is given twice");
      for (const AxisValue& av : axis.values)
        for (const FieldSetting& s : av.settings) {
          // Two axes setting one field would make the factorial's designs depend on axis order.
          for (const Axis& other : spec.axes)
            for (const AxisValue& ov : other.values)
              for (const FieldSetting& os : ov.settings)
                if (os.path == s.path)
                  fail(kv.first, field, "sets " + s.path + ", which the axis " + other.name + " also sets");
        }
      spec.axes.push_back(std::move(axis));
    }
    if (spec.design_count() > kMaxSweepDesigns)
      fail(axes, "axes", fmt::format("the full factorial has more than {} designs", kMaxSweepDesigns));
  }

  void load_designs(const YAML::Node& list, SweepSpec& spec) const {
    if (!list.IsSequence() || list.size() == 0) fail(list, "designs", "expected a list of designs (mappings of fields to values)");
    if (list.size() > kMaxSweepDesigns) fail(list, "designs", fmt::format("at most {} designs", kMaxSweepDesigns));
    std::set<std::string> ids;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node d = list[i];
      const std::string field = fmt::format("designs[{}]", i);
      ExplicitDesign design;
      design.line = line_of(d);
      if (d.IsMap() && d["id"]) {
        design.id = scalar(d["id"], field + ".id");
        bool ok = !design.id.empty() && design.id.size() <= 64 && design.id.front() != '.';
        for (char c : design.id) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
        if (!ok) fail(d["id"], field + ".id", "expected a name of letters, digits, '_', '-' and '.' (at most 64)");
      }
      design.settings = settings(d, field, {"id"});
      if (!design.id.empty() && !ids.insert(design.id).second) fail(d["id"], field + ".id", "id given twice");
      spec.designs.push_back(std::move(design));
    }
  }

  void load_requirements(const YAML::Node& n, SweepSpec& spec) const {
    std::string text;
    if (n.IsScalar()) {
      text = n.Scalar();
    } else if (n.IsSequence()) {
      for (const YAML::Node& item : n) text += (text.empty() ? "" : ",") + scalar(item, "requirements");
    } else {
      fail(n, "requirements", "expected a list such as [P_targ >= 0.95, P_coll <= 0.02]");
    }
    if (text.find_first_not_of(" \t") == std::string::npos) return;  // `requirements: []`: none
    try {
      spec.requirements = parse_constraints(text, source_, "requirements");
    } catch (const InputError& e) {
      throw InputError(source_, line_of(n), "requirements", e.problem());
    }
    for (const Constraint& c : spec.requirements)
      spec.requirements_text += (spec.requirements_text.empty() ? "" : ",") + constraint_text(c);
  }

  void load_run(const YAML::Node& run, SweepSpec& spec) const {
    if (!run.IsMap()) fail(run, "run", "expected a mapping: runs, threads, tradeoff_p_targ, figures");
    for (const auto& kv : run) {
      const std::string key = kv.first.as<std::string>();
      const std::string field = "run." + key;
      if (key == "runs") {
        const double v = number(kv.second, field);
        if (v < 1 || v > 1e9 || v != std::floor(v)) fail(kv.second, field, "expected a whole number of runs >= 1");
        spec.runs = static_cast<std::uint64_t>(v);
      } else if (key == "threads") {
        const double v = number(kv.second, field);
        if (v < 1 || v > 1024 || v != std::floor(v)) fail(kv.second, field, "expected a whole number of threads >= 1");
        spec.threads_per_design = static_cast<unsigned>(v);
      } else if (key == "tradeoff_p_targ") {
        const double v = number(kv.second, field);
        if (!(v >= 0 && v <= 1)) fail(kv.second, field, "expected a probability in [0, 1]");
        spec.tradeoff_p_targ = v;
      } else if (key == "figures") {
        const std::string s = scalar(kv.second, field);
        if (s != "true" && s != "false") fail(kv.second, field, "expected true or false");
        spec.figures = s == "true";
      } else {
        fail(kv.first, field, "unknown key; expected one of: runs, threads, tradeoff_p_targ, figures");
      }
    }
  }

  std::string source_, base_dir_;
};

}  // namespace

bool Axis::numeric() const {
  for (const AxisValue& v : values)
    if (!is_number(v.label)) return false;
  return is_field;
}

std::size_t SweepSpec::design_count() const {
  if (!designs.empty()) return designs.size();
  std::size_t n = 1;
  for (const Axis& a : axes) {
    if (a.values.empty()) return 0;
    if (n > kMaxSweepDesigns) return n;  // already too many; avoid overflow
    n *= a.values.size();
  }
  return n;
}

SweepSpec load_sweep_spec_text(const std::string& yaml_text, const std::string& source_name,
                               const std::string& base_dir) {
  if (yaml_text.size() > kMaxSweepFileBytes)
    throw InputError(source_name, 0, "", fmt::format("larger than {} bytes; not a sweep file", kMaxSweepFileBytes));
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
  try {
    return SpecLoader(source_name, base_dir).load(root);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected YAML structure: " + e.msg);
  }
}

SweepSpec load_sweep_spec(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, 0, "", "not found");
  if (!fs::is_regular_file(status)) throw InputError(path, 0, "", "not a regular file");
  if (fs::file_size(path, ec) > kMaxSweepFileBytes)
    throw InputError(path, 0, "", fmt::format("larger than {} bytes; not a sweep file", kMaxSweepFileBytes));
  if (!std::ifstream(path, std::ios::binary)) throw InputError(path, 0, "", "cannot be read");
  const std::string dir = fs::path(path).parent_path().string();
  return load_sweep_spec_text(read_file_bytes(path), path, dir.empty() ? "." : dir);
}

}  // namespace tradeoff::sweep
