// libFuzzer target: PRISM / PRISM-games console output through the log parser and the result
// readers built on it (single result, Pareto list, PRISM-games Pareto set).
#include "driver/prism_log.h"
#include "driver/prism_results.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = tradeoff::fuzz::as_text(data, size);
  using tradeoff::fuzz::expect_only_input_errors;
  expect_only_input_errors([&] {
    const tradeoff::PrismLog log = tradeoff::parse_prism_log(text);
    (void)log.program_and_version();
    expect_only_input_errors([&] { (void)tradeoff::single_result(log, "fuzz.log"); });
    for (const auto& r : log.results)
      expect_only_input_errors([&] {
        (void)tradeoff::parse_result_value(r.text, "fuzz.log", r.line);
        (void)tradeoff::parse_pareto_list(r.text, "fuzz.log", r.line);
      });
  });
  expect_only_input_errors([&] { (void)tradeoff::parse_games_pareto_set(text, "fuzz.log"); });
  return 0;
}
