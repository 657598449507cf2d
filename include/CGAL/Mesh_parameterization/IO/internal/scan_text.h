// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_SCAN_TEXT_H
#define CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_SCAN_TEXT_H

// What the mesh readers share: the whole file read in one go, a scanner over its text that counts
// lines, and numbers parsed with std::from_chars (no locale, no stream state, no allocation).

#include <charconv>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

// Reads the whole file into `bytes`; on failure `why` says what went wrong.
inline bool read_whole_file(const std::string& filename, std::string& bytes, std::string& why)
{
  std::error_code ec;
  if(std::filesystem::is_directory(filename, ec)) {
    why = "is a directory";
    return false;
  }
  std::FILE* file = std::fopen(filename.c_str(), "rb");
  if(file == nullptr) {
    why = std::strerror(errno);
    return false;
  }
  bytes.clear();
  const auto size = std::filesystem::file_size(filename, ec);
  if(!ec) bytes.resize(std::size_t(size));
  std::size_t filled = std::fread(bytes.data(), 1, bytes.size(), file);
  // a pipe, or a file that grew since its size was taken, goes on past that size
  char more[4096];
  for(std::size_t got; filled == bytes.size() && (got = std::fread(more, 1, sizeof more, file)) > 0;) {
    bytes.append(more, got);
    filled = bytes.size();
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  bytes.resize(filled);
  if(failed) why = "read error";
  return !failed;
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_space(char c) { return is_blank(c) || c == '\n'; }

// What parsing a number gave.
enum class Number { ok, malformed, non_finite };

// Parses the real number that starts at `p` (no leading blank): std::from_chars with a leading '+'
// accepted, as streams accept it. A value too large for a double is non-finite, one too small is 0
// (as strtod rounds it). `p` is moved past the characters that were used.
inline Number parse_real(const char*& p, const char* end, double& x)
{
  const char* s = p;
  if(s != end && *s == '+') {
    ++s;
    if(s != end && (*s == '-' || *s == '+')) return Number::malformed;
  }
  const auto [q, ec] = std::from_chars(s, end, x, std::chars_format::general);
  if(ec == std::errc::invalid_argument) return Number::malformed;
  if(ec == std::errc::result_out_of_range) {
    // the decimal exponent of the first significant digit tells an overflow from an underflow
    const char* c = s;
    const bool negative = c != q && *c == '-';
    if(negative) ++c;
    long long magnitude = 0;
    bool significant = false;
    for(; c != q && *c >= '0' && *c <= '9'; ++c)
      if(significant || *c != '0') { significant = true; ++magnitude; }
    if(c != q && *c == '.')
      for(++c; c != q && *c >= '0' && *c <= '9'; ++c)
        if(!significant) { if(*c != '0') significant = true; else --magnitude; }
    long long exponent = 0;
    if(c != q && (*c == 'e' || *c == 'E')) {
      ++c;
      const bool minus = c != q && *c == '-';
      if(c != q && (*c == '-' || *c == '+')) ++c;
      for(; c != q && *c >= '0' && *c <= '9'; ++c)
        if(exponent < 1000000000) exponent = 10 * exponent + (*c - '0');
      if(minus) exponent = -exponent;
    }
    p = q;
    if(magnitude + exponent > 0) return Number::non_finite;
    x = negative ? -0.0 : 0.0;
    return Number::ok;
  }
  p = q;
  return (x - x == 0) ? Number::ok : Number::non_finite; // false for NaN and infinities
}

// Parses a decimal unsigned integer (no sign) that starts at `p`; false if there is none or it is
// larger than `max`. (A loop of our own for the short decimal indices of mesh files, where
// std::from_chars for integers cost most of an OBJ's parse: results.md, the readers' section.)
inline bool parse_unsigned(const char*& p, const char* end, std::uint64_t& n,
                           std::uint64_t max = std::numeric_limits<std::uint64_t>::max())
{
  const char* q = p;
  std::uint64_t value = 0;
  const std::uint64_t tenth = max / 10, last = max % 10;
  for(; q != end && *q >= '0' && *q <= '9'; ++q) {
    const unsigned digit = unsigned(*q - '0');
    if(value >= tenth && (value > tenth || digit > last)) return false;
    value = 10 * value + digit;
  }
  if(q == p) return false;
  n = value;
  p = q;
  return true;
}

// Parses a decimal signed integer (an optional '-' or '+') that starts at `p`.
inline bool parse_signed(const char*& p, const char* end, std::int64_t& n)
{
  const char* q = p;
  const bool negative = q != end && *q == '-';
  if(q != end && (*q == '-' || *q == '+')) ++q;
  std::uint64_t magnitude = 0;
  const std::uint64_t max = negative ? std::uint64_t(std::numeric_limits<std::int64_t>::max()) + 1
                                     : std::uint64_t(std::numeric_limits<std::int64_t>::max());
  if(!parse_unsigned(q, end, magnitude, max)) return false;
  n = negative ? std::int64_t(0 - magnitude) : std::int64_t(magnitude); // 0 - 2^63 wraps to INT64_MIN
  p = q;
  return true;
}

// A scanner over the text of a file that knows on which line it is. `comment` starts a comment
// that runs to the end of the line ('\0' for formats without comments).
class Text_scanner
{
public:
  Text_scanner(std::string_view text, char comment)
    : p_(text.data()), end_(text.data() + text.size()), begin_(text.data()), comment_(comment) {}

  std::size_t line() const { return line_; }
  bool at_end() const { return p_ == end_; }
  std::size_t remaining() const { return std::size_t(end_ - p_); }
  std::size_t offset() const { return std::size_t(p_ - begin_); }
  const char* position() const { return p_; }

  // skips blanks and a comment, not the end of the line
  void skip_blanks()
  {
    while(p_ != end_ && is_blank(*p_)) ++p_;
    if(p_ != end_ && comment_ != '\0' && *p_ == comment_)
      while(p_ != end_ && *p_ != '\n') ++p_;
  }
  // true when only blanks or a comment remain on the line
  bool at_line_end()
  {
    skip_blanks();
    return p_ == end_ || *p_ == '\n';
  }
  // moves to the start of the next line
  void next_line()
  {
    while(p_ != end_ && *p_ != '\n') ++p_;
    if(p_ != end_) { ++p_; ++line_; }
  }
  // skips blanks, comments and empty lines: afterwards the scanner is on a token or at the end
  void skip_space()
  {
    for(;;) {
      skip_blanks();
      if(p_ == end_ || *p_ != '\n') return;
      ++p_;
      ++line_;
    }
  }
  // the next token of the line (empty at the end of the line), after blanks
  std::string_view token()
  {
    skip_blanks();
    const char* s = p_;
    while(!ends_token()) ++p_;
    return std::string_view(s, std::size_t(p_ - s));
  }
  // the next token of the line, without moving
  std::string_view peek_token()
  {
    const char* keep = p_;
    const std::string_view t = token();
    p_ = keep;
    return t;
  }
  // the next real number of the line; `text` receives its token when it is malformed
  Number real(double& x, std::string_view& text)
  {
    skip_blanks();
    const char* s = p_;
    Number n = parse_real(p_, end_, x);
    if(n != Number::malformed && !ends_token()) n = Number::malformed;
    if(n == Number::malformed) {
      p_ = s;
      text = token();
    }
    return n;
  }
  // the next unsigned integer of the line, at most `max`
  bool unsigned_integer(std::uint64_t& n, std::uint64_t max = std::numeric_limits<std::uint64_t>::max())
  {
    skip_blanks();
    const char* s = p_;
    if(parse_unsigned(p_, end_, n, max) && ends_token()) return true;
    p_ = s;
    return false;
  }

  // for the parsers of tokens with an inner structure (OBJ's "7/3/1")
  const char*& cursor() { return p_; }
  const char* end() const { return end_; }
  bool ends_token() const { return p_ == end_ || is_space(*p_) || (comment_ != '\0' && *p_ == comment_); }

private:
  const char* p_;
  const char* end_;
  const char* begin_;
  char comment_;
  std::size_t line_ = 1;
};

// A token for a message: cut if long, with its non-printable bytes escaped.
inline std::string quote_token(std::string_view token)
{
  std::string out = "'";
  std::size_t n = 0;
  for(unsigned char c : token) {
    if(++n > 40) { out += "..."; break; }
    if(c >= 32 && c < 127) out += char(c);
    else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out + "'";
}

} // namespace internal
} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
