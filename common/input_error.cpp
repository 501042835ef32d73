#include "common/input_error.h"

namespace tradeoff {
namespace {

std::string format_message(const std::string& file, int line, const std::string& field,
                           const std::string& problem) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += ":" + std::to_string(line);
  std::string out = where + ": ";
  if (!field.empty()) out += "field '" + field + "': ";
  return out + problem;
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
