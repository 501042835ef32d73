#include "common/input_error.h"

#include <cstring>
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

EnvironmentError::EnvironmentError(std::string path, const std::string& what, int error_number)
    : std::runtime_error(path + ": " + what + (error_number != 0 ? std::string(": ") + std::strerror(error_number) : "")),
      path_(std::move(path)),
      error_number_(error_number) {}

}  // namespace tradeoff
