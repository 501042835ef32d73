#include "common/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <mutex>
#include <set>
#include <stdexcept>

namespace tradeoff {
namespace {

std::mutex& pending_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::string>& pending() {
  static std::set<std::string> s;
  return s;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // The pid keeps two concurrent processes writing the same directory apart.
  tmp_path_ = path_ + ".tmp." + std::to_string(::getpid());
  {
    std::lock_guard<std::mutex> lock(pending_mutex());
    pending().insert(tmp_path_);
  }
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create output file " + tmp_path_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
  std::lock_guard<std::mutex> lock(pending_mutex());
  pending().erase(tmp_path_);
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed for " + tmp_path_);
  out_.close();
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp_path_ + " to " + path_);
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

void remove_pending_temporaries() {
  // Called on the way out after a signal; a lock could already be held by the interrupted
  // thread, so try it and give up rather than deadlock.
  std::unique_lock<std::mutex> lock(pending_mutex(), std::try_to_lock);
  if (!lock.owns_lock()) return;
  for (const auto& p : pending()) ::unlink(p.c_str());
}

}  // namespace tradeoff
