#pragma once
// Validators for numeric options shared by the subcommands, so that a bad value fails at parsing, before
// any stage runs (CLI11's Range and NonNegativeNumber let NaN through).
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace homap::cli {

/// A finite number in [low, high] (low excluded when `open_low`).
inline CLI::Validator finite_in(double low, double high, bool open_low = false) {
  const std::string range = (open_low ? "(" : "[") + CLI::detail::to_string(low) + ", " +
                            CLI::detail::to_string(high) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double x = 0;
        if (!CLI::detail::lexical_cast(text, x) || !std::isfinite(x) || x > high || (open_low ? x <= low : x < low))
          return "value " + text + " is not a finite number in " + range;
        return {};
      },
      "FLOAT in " + range);
}

/// "auto", or a finite number in (low, high].
inline CLI::Validator auto_or_finite_in(double low, double high) {
  const CLI::Validator number = finite_in(low, high, true);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        if (text == "auto") return {};
        const std::string error = number(text);
        return error.empty() ? error : error + " (nor 'auto')";
      },
      "auto|FLOAT in (" + CLI::detail::to_string(low) + ", " + CLI::detail::to_string(high) + "]");
}

}  // namespace homap::cli
