// StagedDirectory: a command that writes many files over minutes (`tradeoff run`) writes them
// into a hidden staging folder inside the output directory and moves them all in at the end.
#pragma once

#include <string>

namespace tradeoff {

// Interrupted (SIGINT/SIGTERM, an exception) before commit(), the output directory keeps every
// previous file byte for byte and the staging folder disappears; commit() moves the staged files
// over their final names (one rename each, with SIGINT/SIGTERM held back meanwhile), so a
// reader sees either the previous outputs or the new ones, never a mix of two runs.
class StagedDirectory {
 public:
  // `final_dir` must exist; the staging folder is `final_dir/.partial-<pid>`.
  explicit StagedDirectory(const std::string& final_dir);
  ~StagedDirectory();  // removes the staging folder unless commit() succeeded
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::string& path() const { return staging_; }  // where to write
  void commit();  // throws std::runtime_error if a file cannot be moved

 private:
  std::string final_;
  std::string staging_;
  bool committed_ = false;
  int slot_ = -1;  // this folder's entry in the table the signal handler reads
};

// Removes the staging folder of every StagedDirectory not yet committed; async-signal-safe
// (main's signal handler calls it).
void remove_staged_directories();

}  // namespace tradeoff
