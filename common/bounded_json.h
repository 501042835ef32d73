// parse_bounded_json: nlohmann::json parsing for every JSON file the tool reads back (mdp.json,
// pareto.json), with the nesting depth bounded so that a hostile file ("[[[[...") is refused
// with an InputError instead of exhausting the stack. It checks syntax and depth only; the
// caller checks the content. Header-only so that each library keeps its own JSON dependency.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <istream>
#include <limits>
#include <string>
#include <type_traits>

#include "common/input_error.h"

namespace tradeoff {

// Deepest nesting of arrays and objects accepted in an input JSON file. The tool's own files
// need at most 7 levels (mdp.json: root, states, a state, choices, a choice, transitions, a pair).
inline constexpr int kMaxJsonDepth = 32;

// Parsing keeps the whole document: a hostile file of short values (`[0,0,...]`, `[{},{},...]`)
// takes up to 31.7 bytes of memory per byte of file (measured, docs/reliability.md).
inline constexpr std::size_t kJsonBytesPerFileByte = 40;

// Throws InputError naming `path` if parsing it could need more than `max_memory_bytes`
// (0: no cap), judged from its size before anything is read.
inline void check_json_file_memory(const std::string& path, std::size_t max_memory_bytes) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || max_memory_bytes == 0 || size <= max_memory_bytes / kJsonBytesPerFileByte) return;
  auto mib = [](double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", bytes / 1048576.0);
    return std::string(text);
  };
  throw InputError(path, 0, "",
                   "this " + mib(static_cast<double>(size)) + " MiB file needs about " +
                       mib(static_cast<double>(size) * kJsonBytesPerFileByte) + " MiB to read (" +
                       std::to_string(kJsonBytesPerFileByte) + " bytes per byte of file), above the memory cap of " +
                       mib(static_cast<double>(max_memory_bytes)) + " MiB; expected a larger --max-memory");
}

// Parses `in` as Json (nlohmann::json or nlohmann::ordered_json). Throws InputError naming
// `source` for a syntax error, a number out of range (1e999) or nesting deeper than kMaxJsonDepth.
template <class Json>
Json parse_bounded_json(std::istream& in, const std::string& source) {
  struct TooDeep {};
  const auto limit = [](int depth, typename Json::parse_event_t event, Json&) {
    if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth)
      throw TooDeep{};
    return true;
  };
  try {
    return Json::parse(in, limit);
  } catch (const TooDeep&) {
    throw InputError(source, 0, "", "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) +
                                        " levels; expected at most " + std::to_string(kMaxJsonDepth));
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw InputError(source, 0, "", std::string("not valid JSON: ") + e.what());
  }
}

// The integer at `v`, range-checked at the JSON number's full width before it is narrowed to T:
// InputError naming `source` and `field` for a non-integer, a negative value where T is
// unsigned, or a value outside [lo, hi] (4294967298 must not become 2 in an int). A number
// beyond 64 bits reaches nlohmann as a double and is refused with its text.
template <class T, class Json>
T json_integer(const Json& v, const std::string& source, const std::string& field,
               T lo = std::numeric_limits<T>::min(), T hi = std::numeric_limits<T>::max()) {
  static_assert(std::is_integral_v<T> && sizeof(T) <= 8);
  const std::string range = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.template get<std::uint64_t>();
    const bool above_lo = lo < T{1} || u >= static_cast<std::uint64_t>(lo);
    if (above_lo && u <= static_cast<std::uint64_t>(hi)) return static_cast<T>(u);
    throw InputError(source, 0, field, "expected " + range + ", got " + std::to_string(u));
  }
  if (v.is_number_integer()) {  // negative (nlohmann keeps non-negative integers unsigned)
    const std::int64_t i = v.template get<std::int64_t>();
    if constexpr (std::is_signed_v<T>)
      if (i >= static_cast<std::int64_t>(lo) && i <= static_cast<std::int64_t>(hi)) return static_cast<T>(i);
    throw InputError(source, 0, field, "expected " + range + ", got " + std::to_string(i));
  }
  if (v.is_number_float())
    throw InputError(source, 0, field, "expected " + range + ", got " + v.dump());
  throw InputError(source, 0, field, "expected " + range);
}

}  // namespace tradeoff
