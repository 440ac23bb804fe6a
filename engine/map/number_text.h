// Number formatting for the text formats of maps (JSON, YAML, SVG, messages): the shortest
// text that reads back to exactly the same double.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace engine {

/// Shortest decimal text that parses back to exactly `v` ("20", "0.1", "1e-07", "inf", "nan").
inline std::string formatShortest(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// As formatShortest, but always with a fraction or exponent so it reads as a float ("20.0").
inline std::string formatFloat(double v) {
  std::string s = formatShortest(v);
  if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

/// Fixed-point text with `digits` decimals, for human-readable reports ("12.35").
inline std::string formatFixed(double v, int digits) {
  if (!std::isfinite(v)) return formatShortest(v);
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, digits);
  if (res.ec != std::errc()) return formatShortest(v);
  return std::string(buf, res.ptr);
}

/// Concatenates strings and string literals by appending (also sidesteps GCC 12's false
/// -Wrestrict warning on "literal" + std::string chains).
template <class... Parts>
std::string strCat(const Parts&... parts) {
  std::string s;
  (s += ... += parts);
  return s;
}

}  // namespace engine
