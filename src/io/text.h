#pragma once
// Internal helpers for the hand-written mesh readers: whole-file buffers, line cursors, token parsing and
// errors of the form "<file>:<line>: <what>". Hand-written because errors must name lines.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "common/numbers.h"
#include "homap/error.h"

namespace homap::io_detail {

/// The whole file in memory (one read; the parsers then work on string_views).
std::string read_file_contents(const std::string& path);

[[noreturn]] inline void fail(const std::string& file, long line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

/// Text after a UTF-8 byte order mark (which would otherwise glue itself to the first token).
inline std::string_view skip_byte_order_mark(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// Iterates the lines of a buffer, counting them from 1; strips a trailing '\r'.
class LineCursor {
 public:
  /// Starts at byte `start`, which is the beginning of line `lines_before + 1`.
  explicit LineCursor(std::string_view text, size_t start = 0, long lines_before = 0)
      : text_(text), pos_(start), line_number_(lines_before) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++line_number_;
    return true;
  }
  long line_number() const { return line_number_; }
  size_t position() const { return pos_; }

 private:
  std::string_view text_;
  size_t pos_;
  long line_number_;
};

/// Splits a line into whitespace-separated tokens on demand.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}
  bool next(std::string_view& token) {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    if (pos_ >= line_.size()) return false;
    const size_t start = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_])) ++pos_;
    token = line_.substr(start, pos_ - start);
    return true;
  }

 private:
  std::string_view line_;
  size_t pos_ = 0;
};

using common::parse_double;  // whole-token number parsing (src/common/numbers.h)
using common::parse_integer;

inline std::string quoted(std::string_view token) {
  constexpr size_t max = 40;
  std::string out(1, '\'');
  out.append(token.substr(0, max));
  out.append(token.size() > max ? "...'" : "'");
  return out;
}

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
