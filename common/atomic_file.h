// AtomicFile: every output file of the tool is written through this, to a temporary name in
// the target directory and renamed on commit(), so readers never see a half-written file and an
// interrupted run leaves the previous output intact. Not thread-safe per object.
#pragma once

#include <fstream>
#include <string>

namespace tradeoff {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, closes and renames onto the final path; throws std::runtime_error on I/O failure.
  void commit();

 private:
  std::string path_;
  std::string tmp_path_;
  std::ofstream out_;
  bool committed_ = false;
  int slot_ = -1;  // this file's entry in the table the signal handler reads (-1: none)
};

// Convenience: write `content` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& content);

// Removes the temporary files of every AtomicFile still open; async-signal-safe (main's SIGINT /
// SIGTERM handler calls it) and safe to call more than once.
void remove_pending_temporaries();

}  // namespace tradeoff
