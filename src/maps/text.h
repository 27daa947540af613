#pragma once
// Line-numbered tokenizing of the small text formats of input maps (private to the maps stage).
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "common/numbers.h"
#include "common/text.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/surface.h"

namespace homap::maps_detail {

/// Reads a text file line by line, skipping blank lines and '#' comments; errors are "<path>:<line>: what".
class TextLines {
 public:
  /// Values are separated by blanks or commas (CSV-style rows).
  static constexpr common::Separators kSeparators{" \t\r,"};

  explicit TextLines(std::string path, char comment = '#') : path_(std::move(path)), comment_(comment) {
    check_input_file(path_);
    in_.open(path_);
    if (!in_) throw InputError(path_ + ": cannot open file");
  }

  /// Next non-empty line split into tokens; false at the end of the file.
  bool next(std::vector<std::string_view>& tokens) {
    while (std::getline(in_, line_)) {
      std::string_view line(line_);
      if (++number_ == 1) line = common::skip_byte_order_mark(line);
      if (const auto c = line.find(comment_); c != std::string_view::npos) line = line.substr(0, c);
      tokens.clear();
      common::Tokens split(line, kSeparators);
      for (std::string_view token; split.next(token);) tokens.push_back(token);
      if (!tokens.empty()) return true;
    }
    if (in_.bad()) throw InputError(path_ + ": read error");
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(number_) + ": " + what);
  }
  void expect_tokens(const std::vector<std::string_view>& tokens, size_t n, const char* layout) const {
    if (tokens.size() != n)
      fail("expected " + std::to_string(n) + " values (" + layout + "), found " + std::to_string(tokens.size()));
  }
  long long integer(std::string_view token, const char* what) const {
    long long value = 0;
    if (!common::parse_integer(token, value))
      fail(std::string(what) + " '" + std::string(token) + "' is not an integer");
    return value;
  }
  double real(std::string_view token, const char* what) const {
    double value = 0;  // "inf"/"nan" and overflow parse, and are reported as non-finite
    if (!common::parse_double(token, value)) fail(std::string(what) + " '" + std::string(token) + "' is not a number");
    if (!std::isfinite(value)) fail(std::string(what) + " '" + std::string(token) + "' is not finite");
    return value;
  }
  /// An index in [lo, n) (lo = -1 admits "none").
  Index index(std::string_view token, Index n, const char* what, Index lo = 0) const {
    const long long value = integer(token, what);
    if (value < lo || value >= n)
      fail(std::string(what) + " " + std::to_string(value) + " is out of range [" + std::to_string(lo) + ", " +
           std::to_string(n) + ")");
    return Index(value);
  }
  const std::string& path() const { return path_; }
  int line() const { return number_; }

 private:
  std::string path_;
  char comment_;
  std::ifstream in_;
  std::string line_;
  int number_ = 0;
};

}  // namespace homap::maps_detail
