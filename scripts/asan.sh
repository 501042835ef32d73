#!/usr/bin/env bash
# Tests under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/:
#   scripts/asan.sh [CTEST_ARGS...]           the whole suite (about 50 min on two cores)
#   scripts/asan.sh --inputs [CTEST_ARGS...]  the `tradeoff` binary and the tests labelled `inputs`
#                                             (untrusted input, hostile environments; what CI runs)
# CTEST_ARGS are passed to ctest (e.g. -E REGEX to leave tests out). Built with -Werror like the
# Release tree, minus -Wmaybe-uninitialized (see CMakeLists.txt), at -O1 with line tables only:
# the sanitizers' reports keep file:line, and the build takes half the time of -O2 -g.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=() labels=()
if [[ "${1:-}" == --inputs ]]; then
  shift
  targets=(--target input_tests)
  labels=(-L '^inputs$')
fi
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO='-O1 -g1 -DNDEBUG' \
  -DTRADEOFF_SANITIZE=ON -DTRADEOFF_WERROR=ON -DTRADEOFF_BENCH=OFF >/dev/null
cmake --build build-asan -j "$(nproc)" "${targets[@]}"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2 "${labels[@]}" "$@"
