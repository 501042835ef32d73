#include "common/input_error.h"

#include <sstream>

namespace tradeoff {
namespace {

std::string format_message(const std::string& file, int line, const std::string& field,
                           const std::string& problem) {
  std::ostringstream out;
  out << (file.empty() ? "<input>" : file.c_str());
  if (line > 0) out << ':' << line;
  out << ": ";
  if (!field.empty()) out << "field '" << field << "': ";
  out << problem;
  return out.str();
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string problem)
    : std::runtime_error(format_message(file, line, field, problem)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

ExternalError::ExternalError(std::string message, std::string log_path)
    : std::runtime_error(log_path.empty() ? message : message + " (log: " + log_path + ")"),
      log_path_(std::move(log_path)) {}

}  // namespace tradeoff
