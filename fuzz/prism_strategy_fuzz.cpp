// libFuzzer target: PRISM's exported adversary (-exportadv) and states (-exportstates) files.
// The first line "@@" splits the input: adversary before, states after (states optional).
#include "driver/prism_explicit_files.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = tradeoff::fuzz::as_text(data, size);
  const std::size_t at = text.find("\n@@\n");
  const std::string adversary_text = text.substr(0, at == std::string::npos ? text.size() : at + 1);
  const std::string states_text = at == std::string::npos ? std::string() : text.substr(at + 4);
  using tradeoff::fuzz::expect_only_input_errors;
  expect_only_input_errors([&] {
    const tradeoff::AdversaryFile adversary = tradeoff::parse_adversary(adversary_text, "fuzz.adv");
    (void)tradeoff::action_distributions(adversary, "fuzz.adv");
  });
  expect_only_input_errors([&] {
    const tradeoff::StatesFile states = tradeoff::parse_states(states_text, "fuzz.sta");
    for (std::size_t i = 0; i < states.values.size() && i < 8; ++i)
      for (const auto& v : states.variables)
        expect_only_input_errors([&] { (void)states.integer(i, v, "fuzz.sta"); });
  });
  return 0;
}
