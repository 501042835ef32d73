// The sweep file of `tradeoff sweep` (docs/sweep-format.md): a base scenario, the axes of a full
// factorial or an explicit list of designs that vary its fields, and the requirements to judge them by.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solver/query.h"

namespace tradeoff::sweep {

// One scenario field set to a value: "localization_module.on_power_w" = "8".
struct FieldSetting {
  std::string path;        // the field's dotted path in the scenario
  std::string value_yaml;  // the value as YAML flow text ("8", "[1, 2]")
  int line = 0;            // where the sweep file gives it (1-based)
};

// One value an axis takes: its label and the fields it sets (one for a field axis, several
// for a named variant such as `computer: {IPC: {...}, IPC2: {...}}`).
struct AxisValue {
  std::string label;
  std::vector<FieldSetting> settings;
  int line = 0;
};

struct Axis {
  std::string name;  // the field's path, or the variant axis's own name
  int line = 0;
  bool is_field = true;  // false: named variants
  std::vector<AxisValue> values;
  // Every label is a number (the figures then put the axis on a numeric scale).
  bool numeric() const;
};

struct ExplicitDesign {
  std::string id;  // given, or d<index>
  int line = 0;
  std::vector<FieldSetting> settings;
};

struct SweepSpec {
  std::string path;       // the sweep file, as given
  std::string name;
  std::string base_path;  // the base scenario, resolved against the sweep file's folder
  int base_line = 0;
  std::vector<FieldSetting> fixed;          // `set:` applied to every design
  std::vector<Axis> axes;                   // a full factorial over these ...
  std::vector<ExplicitDesign> designs;      // ... or exactly these designs
  std::vector<Constraint> requirements;
  std::string requirements_text;            // "P_targ>=0.95,P_coll<=0.02"
  std::uint64_t runs = 2000;                // closed-loop runs per validated schedule
  double tradeoff_p_targ = 0.97;
  unsigned threads_per_design = 1;
  bool figures = true;                      // each design's own figures (gnuplot)
  // The number of designs the file describes (the factorial's product, or the list's length).
  std::size_t design_count() const;
};

// Limits that keep planning bounded (docs/sweep-format.md).
inline constexpr std::size_t kMaxSweepDesigns = 100000;
inline constexpr std::size_t kMaxSweepFileBytes = 1 << 20;

// Reads and checks the sweep file; InputError with the file, the YAML line and the key. The
// designs' scenarios are checked separately, by plan_designs.
SweepSpec load_sweep_spec(const std::string& path);
SweepSpec load_sweep_spec_text(const std::string& yaml_text, const std::string& source_name,
                               const std::string& base_dir);

}  // namespace tradeoff::sweep
