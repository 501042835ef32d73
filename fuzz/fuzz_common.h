// Shared helpers of the libFuzzer targets: every target feeds the bytes to one reader and
// accepts only the project's own error types. Any other exception, crash, hang or sanitizer
// report is a finding (libFuzzer aborts on an escaping exception).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/input_error.h"

namespace tradeoff::fuzz {

// Size and nesting are fuzzed by amplification: libFuzzer's inputs stay small (-max_len), so an
// input may ask for a piece of itself to be repeated. "\x01N\x01PIECE\x01" (N decimal, at most
// 2^20) becomes PIECE written N times, e.g. "\x01100000\x01[\x01" a 10^5-deep array or
// "\x0150000\x010 0 1 1 on\n\x01" 50000 rows. The text grows to at most kMaxAmplifiedBytes;
// beyond, the rest of the repeats are dropped.
inline constexpr std::size_t kMaxAmplifiedBytes = std::size_t{32} << 20;

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  const std::string raw(reinterpret_cast<const char*>(data), size);
  std::string text;
  std::size_t at = 0;
  while (at < raw.size()) {
    const std::size_t open = raw.find('\x01', at);
    const std::size_t mid = open == std::string::npos ? open : raw.find('\x01', open + 1);
    const std::size_t close = mid == std::string::npos ? mid : raw.find('\x01', mid + 1);
    std::size_t count = 0;
    bool digits = mid != std::string::npos && mid > open + 1 && mid - open - 1 <= 7;
    for (std::size_t k = open + 1; digits && k < mid; ++k) {
      if (raw[k] < '0' || raw[k] > '9') digits = false;
      else count = count * 10 + static_cast<std::size_t>(raw[k] - '0');
    }
    if (close == std::string::npos || !digits || count > (std::size_t{1} << 20)) {
      text += raw.substr(at);
      break;
    }
    text += raw.substr(at, open - at);
    const std::string piece = raw.substr(mid + 1, close - mid - 1);
    for (std::size_t k = 0; k < count && text.size() + piece.size() <= kMaxAmplifiedBytes; ++k) text += piece;
    at = close + 1;
  }
  return text;
}

// Runs `f` and swallows the documented errors (InputError, ExternalError); the readers promise
// nothing else for bad bytes, so any other exception escapes and libFuzzer reports it.
template <typename F>
void expect_only_input_errors(F&& f) {
  try {
    f();
  } catch (const tradeoff::InputError&) {
  } catch (const tradeoff::ExternalError&) {
  }
}

}  // namespace tradeoff::fuzz
