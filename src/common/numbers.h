#pragma once
// Whole-token number parsing shared by the text readers (meshes, loops, input maps): locale-independent
// std::from_chars, an optional leading '+', and false unless the whole token is one number.
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace homap::common {

/// Overflow keeps the sign and yields ±HUGE_VAL (callers report it as non-finite); "inf"/"nan" parse too.
inline bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec == std::errc::result_out_of_range) {
    value = (token.front() == '-' ? -1 : 1) * HUGE_VAL;
    return ptr == token.data() + token.size();
  }
  return ec == std::errc() && ptr == token.data() + token.size();
}

inline bool parse_integer(std::string_view token, long long& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

}  // namespace homap::common
