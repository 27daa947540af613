#pragma once
// The one tokenizer of homap's text readers (meshes and loops in io, map files in maps): line cursors that count
// lines for "<file>:<line>: <what>" errors, and tokens split at a set of separator bytes.
#include <array>
#include <string>
#include <string_view>

namespace homap::common {

/// A set of separator bytes (a lookup table, so tokenizing large meshes stays cheap).
class Separators {
 public:
  constexpr explicit Separators(std::string_view bytes) : table_{} {
    for (const char c : bytes) table_[static_cast<unsigned char>(c)] = true;
  }
  constexpr bool contains(char c) const { return table_[static_cast<unsigned char>(c)]; }

 private:
  std::array<bool, 256> table_;
};

/// Whitespace within a line.
inline constexpr Separators kBlanks{" \t\r\f\v"};

/// Text after a UTF-8 byte order mark (which would otherwise glue itself to the first token).
inline std::string_view skip_byte_order_mark(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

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

/// Splits a line into the runs of non-separator bytes, on demand (`separators` must outlive it).
class Tokens {
 public:
  explicit Tokens(std::string_view line, const Separators& separators = kBlanks)
      : line_(line), separators_(&separators) {}
  bool next(std::string_view& token) {
    while (pos_ < line_.size() && separators_->contains(line_[pos_])) ++pos_;
    if (pos_ >= line_.size()) return false;
    const size_t start = pos_;
    while (pos_ < line_.size() && !separators_->contains(line_[pos_])) ++pos_;
    token = line_.substr(start, pos_ - start);
    return true;
  }

 private:
  std::string_view line_;
  const Separators* separators_;
  size_t pos_ = 0;
};

/// A token for an error message: quoted, cut after 40 bytes.
inline std::string quoted(std::string_view token) {
  constexpr size_t max = 40;
  std::string out(1, '\'');
  out.append(token.substr(0, max));
  out.append(token.size() > max ? "...'" : "'");
  return out;
}

}  // namespace homap::common
