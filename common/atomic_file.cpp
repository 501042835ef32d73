#include "common/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "common/signal_safe_paths.h"

namespace tradeoff {
namespace {

// The temporaries the signal handler removes (see signal_safe_paths.h).
SignalSafePathTable<128> g_pending;

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // The pid keeps two concurrent processes writing the same directory apart.
  tmp_path_ = path_ + ".tmp." + std::to_string(::getpid());
  slot_ = g_pending.add(tmp_path_);
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    g_pending.remove(slot_);  // no destructor runs for an object whose constructor threw
    throw std::runtime_error("cannot create output file " + tmp_path_);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
  g_pending.remove(slot_);
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed for " + tmp_path_);
  out_.close();
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp_path_ + " to " + path_);
  committed_ = true;
  g_pending.remove(slot_);
  slot_ = -1;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

void remove_pending_temporaries() {
  g_pending.for_each([](const char* path) { ::unlink(path); });
}

}  // namespace tradeoff
