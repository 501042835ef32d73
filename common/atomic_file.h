// AtomicFile: every output file of the tool is written through this, to a temporary name in
// the target directory and renamed on commit(), so readers never see a half-written file and an
// interrupted run leaves the previous output intact. Not thread-safe per object.
#pragma once

#include <ostream>
#include <streambuf>
#include <string>

namespace tradeoff {

// A buffered std::streambuf over a POSIX file descriptor that keeps the errno of its first
// failed write, so a full disk or a file size limit is reported with the system's reason.
class FdStreamBuf : public std::streambuf {
 public:
  FdStreamBuf();
  ~FdStreamBuf() override;
  FdStreamBuf(const FdStreamBuf&) = delete;
  FdStreamBuf& operator=(const FdStreamBuf&) = delete;

  bool open(const std::string& path);  // false with error() = errno on failure
  bool close();                        // flushes and closes; false with error() set on failure
  int error() const { return error_; }

 protected:
  int_type overflow(int_type ch) override;
  int sync() override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  bool flush_buffer();
  bool write_all(const char* data, std::size_t size);
  int fd_ = -1;
  int error_ = 0;
  char buffer_[1 << 16];
};

class AtomicFile {
 public:
  // Throws EnvironmentError (path and the system's reason) if the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, closes and renames onto the final path; throws EnvironmentError on I/O failure
  // (ENOSPC, EDQUOT, EFBIG, EIO, ...), naming the file and the system's reason.
  void commit();

 private:
  std::string path_;
  std::string tmp_path_;
  FdStreamBuf buf_;
  std::ostream out_;
  bool committed_ = false;
  int slot_ = -1;  // this file's entry in the table the signal handler reads (-1: none)
};

// Convenience: write `content` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& content);

// Removes the temporary files of every AtomicFile still open; async-signal-safe (main's SIGINT /
// SIGTERM handler calls it) and safe to call more than once.
void remove_pending_temporaries();

}  // namespace tradeoff
