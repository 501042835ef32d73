// libFuzzer target: PRISM explicit model files through read_explicit_model. One input holds
// the .tra, the .lab and an optional .trew separated by lines "@@"; seeds are exported models.
#include <sstream>
#include <vector>

#include "exporters/explicit_reader.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = tradeoff::fuzz::as_text(data, size);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (parts.size() < 2) {
    const std::size_t at = text.find("\n@@\n", start);
    if (at == std::string::npos) break;
    parts.push_back(text.substr(start, at + 1 - start));
    start = at + 4;
  }
  parts.push_back(text.substr(start));
  while (parts.size() < 2) parts.emplace_back();

  std::istringstream tra(parts[0]), lab(parts[1]);
  std::istringstream trew(parts.size() > 2 ? parts[2] : std::string());
  tradeoff::exporters::ExplicitSources sources;
  sources.tra = &tra;
  sources.tra_name = "fuzz.tra";
  sources.lab = &lab;
  sources.lab_name = "fuzz.lab";
  if (parts.size() > 2) sources.trew.emplace_back(&trew, "fuzz-energy.trew");
  sources.max_memory_bytes = std::size_t{64} << 20;  // amplified inputs reach the cap
  tradeoff::fuzz::expect_only_input_errors(
      [&] { (void)tradeoff::exporters::read_explicit_model(sources); });
  return 0;
}
