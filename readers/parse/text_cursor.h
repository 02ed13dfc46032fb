#pragma once
// Line-by-line reading of a text buffer for the mesh parsers: line numbers for error
// messages, '#' comments, CR/LF endings, and number tokens parsed without locale or
// allocation. Internal to shellmaps_parse.
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace shellmaps::parse_detail {

// Splits a buffer into lines; `number` is 1-based and names the line in errors.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  // Next line without its end-of-line characters and without a '#' comment.
  // Returns false at the end of the buffer.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    pos_ = stop == text_.size() ? stop : stop + 1;
    ++number_;
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int number_ = 0;
};

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Splits one line into whitespace-separated tokens.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}
  bool next(std::string_view& tok) {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    if (pos_ >= line_.size()) return false;
    const size_t start = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_])) ++pos_;
    tok = line_.substr(start, pos_ - start);
    return true;
  }
  bool empty_rest() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    return pos_ >= line_.size();
  }

 private:
  std::string_view line_;
  size_t pos_ = 0;
};

// The whole token as a double ("nan"/"inf" parse, and are rejected by the caller).
inline bool to_double(std::string_view tok, double& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

// The whole token as a 64-bit integer.
inline bool to_int64(std::string_view tok, int64_t& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

// A token quoted for an error message, cut to a readable length, non-printables as '?'.
inline std::string quote(std::string_view tok) {
  std::string s = "'";
  for (size_t i = 0; i < tok.size() && i < 24; ++i) {
    const unsigned char c = static_cast<unsigned char>(tok[i]);
    s += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (tok.size() > 24) s += "...";
  return s + "'";
}

inline std::string at_line(int line) { return "line " + std::to_string(line) + ": "; }

}  // namespace shellmaps::parse_detail

namespace shellmaps::parse_detail {

// Index of the first corner of polygon `ids` (n entries) that repeats an earlier one, or -1.
inline int repeated_corner(const int* ids, int n) {
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < i; ++j)
      if (ids[i] == ids[j]) return i;
  return -1;
}

}  // namespace shellmaps::parse_detail
