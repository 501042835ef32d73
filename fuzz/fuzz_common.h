// Shared helpers of the libFuzzer targets: every target feeds the bytes to one reader and
// accepts only the project's own error types. Any other exception, crash, hang or sanitizer
// report is a finding (libFuzzer aborts on an escaping exception).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/input_error.h"

namespace tradeoff::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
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
