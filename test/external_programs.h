// What a test that needs a real external program (PRISM, PRISM-games) does when it is absent:
// skip with the reason, or fail where TRADEOFF_REQUIRE_PRISM=1 says every such test must run (CI),
// since a skipped test of the real program is not a pass.
#pragma once

#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

namespace tradeoff::test {

inline bool prism_required() {
  const char* v = std::getenv("TRADEOFF_REQUIRE_PRISM");
  return v != nullptr && std::strcmp(v, "") != 0 && std::strcmp(v, "0") != 0;
}

}  // namespace tradeoff::test

// In a TEST body: skips the test with `message`, or fails it under TRADEOFF_REQUIRE_PRISM=1.
#define TRADEOFF_SKIP_WITHOUT_PRISM(message)                                                  \
  do {                                                                                        \
    if (::tradeoff::test::prism_required()) {                                                 \
      GTEST_FAIL() << message                                                                 \
                   << " -- and TRADEOFF_REQUIRE_PRISM is set, so this real-PRISM test must run"; \
    } else {                                                                                  \
      GTEST_SKIP() << message;                                                                \
    }                                                                                         \
  } while (0)
