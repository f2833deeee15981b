#include "io/toml_limits.hpp"

#include <vector>

#include "ascendo/core/error.hpp"

namespace ascendo::detail {
namespace {

// One pass over the text with a small explicit stack: a key (a header's or a
// key-value pair's) is counted component by component; '[' and '{' in a value
// open a level, ']' and '}' close it; strings and comments are skipped.
class TomlScanner {
 public:
  TomlScanner(const std::string& text, const std::string& source) : s_(text), source_(source) {}

  void run() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        newline();
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        advance();
        continue;
      }
      if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n') advance();
        continue;
      }
      if (expect_key_) {
        if (c == '[' && stack_.empty()) header();
        else if (c == '}' && !stack_.empty() && stack_.back().kind == '{') close();  // `{}`, or a trailing comma
        else key();
        continue;
      }
      value_char(c);
    }
  }

 private:
  struct Level {
    char kind;  // '[' or '{'
    int depth;  // nesting depth of the values inside
  };

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(source_, "line " + std::to_string(line_), problem);
  }

  void advance() {
    if (++col_ > kMaxTomlLineBytes) {
      fail("longer than " + std::to_string(kMaxTomlLineBytes) + " bytes (the limit for a line)");
    }
    ++i_;
  }

  void newline() {
    ++i_;
    ++line_;
    col_ = 0;
    if (stack_.empty()) expect_key_ = true;  // a new key-value pair or header
  }

  int depth() const { return stack_.empty() ? header_depth_ : stack_.back().depth; }

  void check_depth(int d) const {
    if (d > kMaxTomlDepth) {
      fail("nested deeper than " + std::to_string(kMaxTomlDepth) +
           " levels (table headers, dotted keys, inline tables and arrays together)");
    }
  }

  // A quoted string starting at i_ (basic or literal, single- or multi-line).
  void string() {
    const char q = s_[i_];
    const bool multi = i_ + 2 < s_.size() && s_[i_ + 1] == q && s_[i_ + 2] == q;
    const std::size_t open = multi ? 3 : 1;
    for (std::size_t k = 0; k < open; ++k) advance();
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        if (!multi) return;  // unterminated: the parser reports it
        ++i_;
        ++line_;
        col_ = 0;
        continue;
      }
      if (c == '\\' && q == '"') {
        advance();
        if (i_ < s_.size() && s_[i_] != '\n') advance();
        continue;
      }
      if (c == q) {
        if (!multi) {
          advance();
          return;
        }
        if (i_ + 2 < s_.size() && s_[i_ + 1] == q && s_[i_ + 2] == q) {
          for (int k = 0; k < 3; ++k) advance();
          while (i_ < s_.size() && s_[i_] == q) advance();  // up to two quotes may end the content
          return;
        }
      }
      advance();
    }
  }

  // A key up to its terminator (`=`, or `]` in a header); returns its component count.
  int key_components(char terminator) {
    const std::size_t start = i_;
    int components = 1;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == terminator || c == '\n' || c == '#') break;
      if (c == '"' || c == '\'') {
        string();
      } else {
        if (c == '.') {
          ++components;
          check_depth(depth() + components);
        }
        advance();
      }
      if (i_ - start > kMaxTomlKeyBytes) {
        fail("has a key longer than " + std::to_string(kMaxTomlKeyBytes) + " bytes");
      }
    }
    return components;
  }

  void header() {
    advance();
    if (i_ < s_.size() && s_[i_] == '[') advance();
    header_depth_ = 0;  // a header names its table from the root
    header_depth_ = key_components(']');
    check_depth(header_depth_);
    while (i_ < s_.size() && s_[i_] == ']') advance();
  }

  void key() {
    const int components = key_components('=');
    value_depth_ = depth() + components;
    check_depth(value_depth_);
    if (i_ < s_.size() && s_[i_] == '=') advance();
    expect_key_ = false;
  }

  void open(char kind) {
    const int d = value_depth_ + 1;
    check_depth(d);
    stack_.push_back({kind, d});
    value_depth_ = d;
    expect_key_ = kind == '{';
    advance();
  }

  void close() {
    stack_.pop_back();
    value_depth_ = depth();
    expect_key_ = false;
    advance();
  }

  void value_char(char c) {
    if (c == '"' || c == '\'') {
      string();
    } else if (c == '[' || c == '{') {
      open(c);
    } else if ((c == ']' || c == '}') && !stack_.empty()) {
      close();
    } else if (c == ',' && !stack_.empty()) {
      if (stack_.back().kind == '{') expect_key_ = true;
      value_depth_ = depth();
      advance();
    } else {
      advance();
    }
  }

  const std::string& s_;
  const std::string& source_;
  std::size_t i_ = 0, col_ = 0;
  long line_ = 1;
  std::vector<Level> stack_;
  int header_depth_ = 0, value_depth_ = 0;
  bool expect_key_ = true;
};

}  // namespace

void check_toml_limits(const std::string& text, const std::string& source) {
  TomlScanner(text, source).run();
}

}  // namespace ascendo::detail
