// OutputGuard: no command writes over a file it reads, or over a file of an output directory
// that another command reads (mdp.json, pareto.json, scenario.yaml, schedules ...). Each command
// names its inputs and where it writes; a clash is refused before anything is written.
#pragma once

#include <string>
#include <vector>

namespace tradeoff::cli {

// True when `a` and `b` are one file: the same inode (a symlink or a hard link to it), or, for
// a path that does not exist yet, the same path once symlinks and "." / ".." are resolved.
bool same_file(const std::string& a, const std::string& b);

class OutputGuard {
 public:
  // `role`: what the file is to this command, e.g. "the MDP this command reads".
  void reads(const std::string& path, const std::string& role);

  // A file written at a path the user chose (`schedule -o FILE`), described as `what` ("the
  // schedule"). Refused (InputError naming `option`, exit 2) when it is one of the inputs, or a
  // file that commands read from an output directory (OUT/mdp.json, OUT/schedules/*.csv ...).
  void check_file(const std::string& path, const std::string& option, const std::string& what) const;

  // An output directory and the entries the command writes there, relative to it: a name
  // ("mdp.json"), a folder ("figures/": everything below it) or a prefix ("model*": every file
  // whose name starts so). Refused when the directory is an input file, or when an input lies
  // at one of those entries (`run` given OUT/pareto.json as its scenario).
  void check_directory(const std::string& dir, const std::string& option,
                       const std::vector<std::string>& writes) const;

  // `dir` receives results derived from the MDP `mdp_read`; refused when `dir` holds an
  // mdp.json that is another one, whose files (pareto.json, the models) would then disagree with it.
  static void check_same_mdp(const std::string& dir, const std::string& option, const std::string& mdp_read,
                             const std::string& what);

 private:
  struct Input {
    std::string path, role;
  };
  std::vector<Input> inputs_;
};

}  // namespace tradeoff::cli
