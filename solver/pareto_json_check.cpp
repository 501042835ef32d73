#include "solver/pareto_json_check.h"

#include <cstdint>

#include "common/bounded_json.h"
#include "common/input_error.h"

namespace tradeoff {

void check_pareto_json_numbering(const nlohmann::json& root, const std::string& path) {
  if (!root.is_object()) throw InputError(path, 0, "(root)", "expected a JSON object");
  if (root.contains("version")) (void)json_integer<int>(root["version"], path, "version", 1, 2);
  if (!root.contains("vertices") || !root["vertices"].is_array()) return;  // the readers name it
  const auto& vertices = root["vertices"];
  const auto count = static_cast<std::int64_t>(vertices.size());
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const std::string field = "vertices[" + std::to_string(k) + "].vertex";
    if (!vertices[k].is_object() || !vertices[k].contains("vertex")) continue;
    const auto v = json_integer<std::int64_t>(vertices[k]["vertex"], path, field, 1, count);
    if (v != static_cast<std::int64_t>(k) + 1)
      throw InputError(path, 0, field, "expected " + std::to_string(k + 1) + " (vertices are numbered in order), got " +
                                           std::to_string(v));
  }
  for (const char* reference : {"sigma_on", "sigma_off"})
    if (root.contains(reference) && root[reference].is_object() && root[reference].contains("vertex") &&
        !root[reference]["vertex"].is_null())
      (void)json_integer<std::int64_t>(root[reference]["vertex"], path, std::string(reference) + ".vertex", 1, count);
}

}  // namespace tradeoff
