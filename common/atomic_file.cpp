#include "common/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "common/input_error.h"
#include "common/signal_safe_paths.h"

namespace tradeoff {
namespace {

// The temporaries the signal handler removes (see signal_safe_paths.h).
SignalSafePathTable<128> g_pending;

}  // namespace

FdStreamBuf::FdStreamBuf() { setp(buffer_, buffer_ + sizeof buffer_); }

FdStreamBuf::~FdStreamBuf() {
  if (fd_ >= 0) ::close(fd_);
}

bool FdStreamBuf::open(const std::string& path) {
  // Mode 0666 less the umask, as std::ofstream creates files.
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) error_ = errno;
  return fd_ >= 0;
}

bool FdStreamBuf::write_all(const char* data, std::size_t size) {
  if (error_ != 0 || fd_ < 0) return false;
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = n < 0 ? errno : EIO;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool FdStreamBuf::flush_buffer() {
  const std::size_t pending = static_cast<std::size_t>(pptr() - pbase());
  setp(buffer_, buffer_ + sizeof buffer_);
  return write_all(buffer_, pending);
}

FdStreamBuf::int_type FdStreamBuf::overflow(int_type ch) {
  if (!flush_buffer()) return traits_type::eof();
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
  }
  return traits_type::not_eof(ch);
}

int FdStreamBuf::sync() { return flush_buffer() ? 0 : -1; }

std::streamsize FdStreamBuf::xsputn(const char* s, std::streamsize n) {
  const std::size_t room = static_cast<std::size_t>(epptr() - pptr());
  const std::size_t size = static_cast<std::size_t>(n);
  if (size <= room) {
    std::memcpy(pptr(), s, size);
    pbump(static_cast<int>(size));
    return n;
  }
  if (!flush_buffer()) return 0;
  if (size >= sizeof buffer_) return write_all(s, size) ? n : 0;
  std::memcpy(pptr(), s, size);
  pbump(static_cast<int>(size));
  return n;
}

bool FdStreamBuf::close() {
  bool ok = flush_buffer();
  if (fd_ >= 0) {
    // close() reports delayed write errors of some file systems (NFS, quotas).
    if (::close(fd_) != 0 && error_ == 0) {
      error_ = errno;
      ok = false;
    }
    fd_ = -1;
  }
  return ok && error_ == 0;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), out_(&buf_) {
  // The pid keeps two concurrent processes writing the same directory apart.
  tmp_path_ = path_ + ".tmp." + std::to_string(::getpid());
  slot_ = g_pending.add(tmp_path_);
  if (!buf_.open(tmp_path_)) {
    g_pending.remove(slot_);  // no destructor runs for an object whose constructor threw
    throw EnvironmentError(tmp_path_, "cannot create this output file", buf_.error());
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    buf_.close();
    std::remove(tmp_path_.c_str());
  }
  g_pending.remove(slot_);
}

void AtomicFile::commit() {
  out_.flush();
  if (!buf_.close() || !out_)
    throw EnvironmentError(tmp_path_, "cannot write this output file", buf_.error() != 0 ? buf_.error() : EIO);
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0)
    throw EnvironmentError(path_, "cannot rename " + tmp_path_ + " onto this file", errno);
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
