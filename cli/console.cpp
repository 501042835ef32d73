#include "cli/console.h"

#include <iostream>

namespace tradeoff::cli {

Console::Console(bool quiet) : quiet_(quiet) {}

std::ostream& Console::out() const { return quiet_ ? discard_ : std::cout; }

std::ostream& Console::result() const { return std::cout; }

void Console::note(const std::string& text) const {
  if (!quiet_) std::cerr << "note: " << text << "\n";
}

void Console::warning(const std::string& text) { std::cerr << "warning: " << text << "\n"; }

}  // namespace tradeoff::cli
