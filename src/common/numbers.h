#pragma once
// Whole-token number parsing shared by the text readers (meshes, loops, input maps): locale-independent
// std::from_chars, an optional leading '+', and false unless the whole token is one number.
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace homap::common {

/// Overflow keeps the sign and yields ±HUGE_VAL (callers report it as non-finite), underflow rounds to a
/// subnormal or ±0 as strtod does; "inf"/"nan" parse too.
inline bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char *begin = token.data(), *end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    long double wide = 0;  // x86 long double reaches 1e±4931; rounding it gives the subnormal, 0 or ±inf
    if (std::from_chars(begin, end, wide).ec == std::errc()) {
      value = static_cast<double>(wide);
    } else {
      const bool underflow = token.find("e-") != std::string_view::npos || token.find("E-") != std::string_view::npos;
      value = (token.front() == '-' ? -1 : 1) * (underflow ? 0.0 : HUGE_VAL);
    }
    return ptr == end;
  }
  return ec == std::errc() && ptr == end;
}

inline bool parse_integer(std::string_view token, long long& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

}  // namespace homap::common
