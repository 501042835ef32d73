// libFuzzer target: scenario YAML text through load_scenario_text.
#include "abstraction/scenario_loader.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = tradeoff::fuzz::as_text(data, size);
  tradeoff::fuzz::expect_only_input_errors(
      [&] { (void)tradeoff::load_scenario_text(text, "fuzz.yaml"); });
  return 0;
}
