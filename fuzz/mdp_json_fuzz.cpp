// libFuzzer target: mdp.json text through read_mdp_json.
#include <sstream>

#include "abstraction/mdp_json.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(tradeoff::fuzz::as_text(data, size));
  tradeoff::fuzz::expect_only_input_errors(
      [&] { (void)tradeoff::read_mdp_json(in, "fuzz.json"); });
  return 0;
}
