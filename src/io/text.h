#pragma once
// Internal helpers for the hand-written mesh readers: whole-file buffers, token parsing and errors of the form
// "<file>:<line>: <what>". Hand-written because errors must name lines.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "common/numbers.h"
#include "common/text.h"
#include "homap/error.h"

namespace homap::io_detail {

/// The whole file in memory (one read; the parsers then work on string_views).
std::string read_file_contents(const std::string& path);

[[noreturn]] inline void fail(const std::string& file, long line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

using common::LineCursor;  // the shared tokenizer (src/common/text.h)
using common::quoted;
using common::skip_byte_order_mark;
using common::Tokens;
using common::parse_double;  // whole-token number parsing (src/common/numbers.h)
using common::parse_integer;

inline bool all_finite(const double* xyz) {
  return std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
}

/// ".obj", ".off", ".ply", ... of a path, lowercased ("" when there is none).
inline std::string lowercase_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace homap::io_detail
