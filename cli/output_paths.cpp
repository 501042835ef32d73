#include "cli/output_paths.h"

#include <filesystem>

#include "common/input_error.h"

namespace tradeoff::cli {
namespace {

namespace fs = std::filesystem;

fs::path resolved(const std::string& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

// The files the commands read from an output directory, with what they are to them.
struct OutFile {
  const char* name;  // relative to the directory; a trailing '/' is a whole folder
  const char* role;
};
constexpr OutFile kOutInputs[] = {
    {"mdp.json", "the MDP of that output directory, which pareto, schedule, simulate, export, compare and crosscheck read"},
    {"mdp-held-out.json", "the held-out MDP of that output directory, which --held-out reads"},
    {"pareto.json", "the Pareto front of that output directory, which schedule, compare and sweep read"},
    {"scenario.yaml", "the scenario of that output directory, which simulate reads"},
    {"scenario.hash", "the scenario stamp of that output directory, which every command writing there checks"},
    {"validation.json", "the validation of that output directory, which sweep reads"},
    {"schedules/", "a schedule `run` validated, which report.md describes and crosscheck reads"},
    {"model.tra", "the explicit model of that output directory, which pareto and export read"},
    {"model.lab", "the explicit model's labels, which pareto and export read"},
    {"plan.json", "the sweep's plan, which sweep --collect and --design read"},
    {"sweep.yaml", "the sweep file of that output directory, which sweep reads"},
    {"sweep-design.json", "a sweep design's result, which sweep reads"},
};

// A tradeoff output directory: one a command has written (a run, an abstraction, a sweep).
bool is_output_directory(const fs::path& dir) {
  std::error_code ec;
  for (const char* mark : {"scenario.hash", "mdp.json", "plan.json", "pareto.json"})
    if (fs::exists(dir / mark, ec)) return true;
  return false;
}

// `rel` (relative to an output directory) matches `entry` as documented in check_directory.
bool matches(const std::string& rel, const std::string& entry) {
  if (entry.empty()) return false;
  if (entry.back() == '/') return rel.compare(0, entry.size(), entry) == 0;
  if (entry.back() == '*')
    return rel.find('/') == std::string::npos && rel.compare(0, entry.size() - 1, entry, 0, entry.size() - 1) == 0;
  return rel == entry;
}

// `path` relative to `dir` when it lies inside it, else "".
std::string inside(const fs::path& dir, const std::string& path) {
  const fs::path rel = resolved(path).lexically_relative(dir);
  const std::string text = rel.generic_string();
  if (text.empty() || text == "." || text.rfind("..", 0) == 0) return "";
  return text;
}

[[noreturn]] void refuse(const std::string& path, const std::string& option, const std::string& what,
                         const std::string& role) {
  throw InputError("command line", 0, option,
                   option + " " + path + " would write " + what + " over " + role + "; expected another " + option +
                       " (no command writes over its inputs, docs/reliability.md)");
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  return resolved(a) == resolved(b);
}

void OutputGuard::reads(const std::string& path, const std::string& role) {
  if (!path.empty()) inputs_.push_back({path, role});
}

void OutputGuard::check_file(const std::string& path, const std::string& option, const std::string& what) const {
  for (const Input& in : inputs_)
    if (same_file(path, in.path)) refuse(path, option, what, in.role + " (" + in.path + ")");
  const fs::path target = resolved(path);
  const fs::path dir = target.parent_path();
  // OUT/schedules/NAME.csv is checked from OUT; every other name from its own directory.
  for (const fs::path& out : {dir, dir.parent_path()}) {
    if (!is_output_directory(out)) continue;
    const std::string rel = target.lexically_relative(out).generic_string();
    for (const OutFile& f : kOutInputs)
      if (matches(rel, f.name)) refuse(path, option, what, std::string(f.role));
  }
}

void OutputGuard::check_directory(const std::string& dir, const std::string& option,
                                  const std::vector<std::string>& writes) const {
  const fs::path d = resolved(dir);
  std::error_code ec;
  for (const Input& in : inputs_) {
    if (same_file(dir, in.path) && !fs::is_directory(in.path, ec))
      refuse(dir, option, "an output directory", in.role + " (" + in.path + ")");
    const std::string rel = inside(d, in.path);
    for (const std::string& w : writes) {
      // By path (symlinks resolved), and by inode for a file there that is a hard link of the input.
      const bool by_path = !rel.empty() && matches(rel, w);
      const bool by_inode = w.back() != '/' && w.back() != '*' && fs::exists(d / w, ec) &&
                            same_file((d / w).string(), in.path);
      if (by_path || by_inode)
        refuse(dir, option, (d / (by_path ? rel : w)).filename().string() + " (an output of this command)",
               in.role + " (" + in.path + ")");
    }
  }
}

void OutputGuard::check_same_mdp(const std::string& dir, const std::string& option, const std::string& mdp_read,
                                 const std::string& what) {
  const fs::path there = fs::path(dir) / "mdp.json";
  std::error_code ec;
  if (!fs::exists(there, ec) || same_file(there.string(), mdp_read)) return;
  throw InputError("command line", 0, option,
                   option + " " + dir + " holds another MDP (" + there.string() + ") than the one this command reads (" +
                       mdp_read + "): " + what + " written there would not belong to it; expected the input's own "
                       "directory or one without an mdp.json");
}

}  // namespace tradeoff::cli
