#include "core/toml_guard.h"

#include <cstdio>
#include <fstream>
#include <vector>

#include "core/error.h"

namespace vitrail {

namespace {

// One pass over the text with just enough of TOML's grammar to know, at every character, whether it
// is inside a string or a comment, part of a key or of a value, and how deep the container it lands
// in is. Where the text is not valid TOML toml++ stops at its first error, so whatever this pass
// makes of the rest cannot matter; where it is valid, the depth counted is the document's own.
class Scanner {
public:
  Scanner(std::string_view text, const std::string& file) : s_(text), file_(file) {}

  void run() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // toml++ skips a UTF-8 byte order mark
    while (i_ < s_.size()) {
      const auto c = static_cast<unsigned char>(s_[i_]);
      if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
        continue;
      }
      if ((c == '"' || c == '\'') && at_token_start()) {
        started_ = true;
        string();
        continue;
      }
      if (c >= 0x80)
        fail(character() + " outside a string or comment (TOML allows only ASCII there: quote the key or the text)");
      if (c == '\n') {
        if (frames_.empty()) {  // a top-level statement ends with its line
          mode_ = Mode::key;
          key_base_ = header_depth_;
          dots_ = 0;
          started_ = false;
        }
      } else if (c != ' ' && c != '\t' && c != '\r') {
        structure(static_cast<char>(c));
      }
      step();
    }
  }

private:
  enum class Mode { key, header, after_header, value };
  struct Frame {
    bool array;  ///< an array, else an inline table
    int depth;
  };

  void structure(char c) {
    switch (mode_) {
      case Mode::key:
        if (c == '[' && frames_.empty() && !started_) {
          mode_ = Mode::header;
          dots_ = 0;
          array_table_ = i_ + 1 < s_.size() && s_[i_ + 1] == '[';
          if (array_table_) step();
        } else if (c == '.') {
          deeper(key_base_ + ++dots_);
        } else if (c == '=') {
          mode_ = Mode::value;
          value_depth_ = key_base_ + dots_;
        }
        started_ = true;
        break;
      case Mode::header:
        if (c == '.') {
          deeper(++dots_ + 1 + (array_table_ ? 1 : 0));
        } else if (c == ']') {
          header_depth_ = dots_ + 1 + (array_table_ ? 1 : 0);
          deeper(header_depth_);
          mode_ = Mode::after_header;
        }
        break;
      case Mode::after_header:
        break;
      case Mode::value: {
        const int container = !frames_.empty() && frames_.back().array ? frames_.back().depth : value_depth_;
        // Inside a token (1[ …) a bracket is not an array or a table for toml++: it is still reading
        // the number or bare word, so it opens nothing here either.
        if ((c == '[' || c == '{') && at_token_start()) {
          opened_ = i_;
          frames_.push_back({c == '[', container + 1});
          deeper(container + 1);
          if (c == '{') enter_inline_key();
        } else if (c == ']' && !frames_.empty() && frames_.back().array) {
          frames_.pop_back();
        } else if (c == '}' && !frames_.empty() && !frames_.back().array) {
          frames_.pop_back();
        } else if (c == ',' && !frames_.empty() && !frames_.back().array) {
          enter_inline_key();
        }
        break;
      }
    }
  }

  // In valid TOML a quote opens a string only where a key or a value begins: after a blank, a line
  // start, '=', ',', '[' or '{', or a key's '.'. Inside a token (19'9 …) toml++ is reading a number or a bare
  // word, so what follows is not string text and is checked as any other character.
  bool at_token_start() const {
    if (i_ == 0 || (i_ == 3 && s_.substr(0, 3) == "\xEF\xBB\xBF")) return true;
    switch (s_[i_ - 1]) {
      case ' ': case '\t': case '\r': case '\n': case '=': case ',':
        return true;
      case '[': case '{':  // in a value, only a bracket that opened an array or an inline table
        return mode_ != Mode::value || opened_ + 1 == i_;
      case '.':  // a dotted key's next part; in a value (2.'x') the dot belongs to a number
        return mode_ != Mode::value;
      default:
        return false;
    }
  }

  void enter_inline_key() {
    mode_ = Mode::key;
    key_base_ = frames_.back().depth;
    dots_ = 0;
  }

  void deeper(int depth) const {
    if (depth > kMaxTomlDepth)
      fail("the document nests deeper than " + std::to_string(kMaxTomlDepth) +
           " levels (tables, dotted keys, arrays and inline tables together)");
  }

  // A string from its opening delimiter to its end (or to the end of its line, where a single-line
  // string without its closing delimiter is an error for toml++ too).
  void string() {
    const char q = s_[i_];
    const bool multi = s_.substr(i_, 3) == std::string(3, q);
    i_ += multi ? 3 : 1;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (multi && c == q && s_.substr(i_, 3) == std::string(3, q)) {
        i_ += 3;
        for (int extra = 0; extra < 2 && i_ < s_.size() && s_[i_] == q; ++extra) ++i_;  // """a"""" ends a"
        return;
      }
      if (!multi && (c == q || c == '\n')) {
        if (c == q) ++i_;
        return;
      }
      if (q == '"' && c == '\\') {
        step();
        if (i_ >= s_.size()) return;
        if (multi) backslash_in_multiline();
        else step();  // the escaped character (an escape's hex digits are ordinary characters)
        continue;
      }
      step();
    }
  }

  // toml++ asks whether the character after a backslash in a multi-line basic string is whitespace
  // and, after a line-ending backslash, whether each following character is.
  void backslash_in_multiline() {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    const std::string why = " after a backslash in a multi-line string (toml++ 3.3.0 cannot classify it there safely: "
                            "move it off the continued line or write it as a \\u escape)";
    if (static_cast<unsigned char>(s_[i_]) >= 0x80) fail(character() + why);
    if (!blank(s_[i_])) {
      step();
      return;
    }
    while (i_ < s_.size() && blank(s_[i_])) step();
    if (i_ < s_.size() && static_cast<unsigned char>(s_[i_]) >= 0x80) fail(character() + why);
  }

  void step() {
    if (s_[i_] == '\n') {
      ++line_;
      line_start_ = i_ + 1;
    }
    ++i_;
  }

  // "character U+00E9" for the UTF-8 sequence at i_ ("byte 0xFF" where it is not UTF-8).
  std::string character() const {
    const auto b = [&](std::size_t k) { return i_ + k < s_.size() ? static_cast<unsigned char>(s_[i_ + k]) : 0u; };
    const unsigned lead = b(0);
    const int length = lead >= 0xF0 && lead < 0xF8 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "byte 0x%02X", lead);
    if (length == 0) return buf;
    unsigned cp = lead & (0x7Fu >> length);
    for (int k = 1; k < length; ++k) {
      if ((b(static_cast<std::size_t>(k)) & 0xC0u) != 0x80u) return buf;
      cp = (cp << 6) | (b(static_cast<std::size_t>(k)) & 0x3Fu);
    }
    std::snprintf(buf, sizeof buf, "character U+%04X", cp);
    return buf;
  }

  // FILE:LINE:COLUMN as toml++ counts them (columns in code points, from 1).
  [[noreturn]] void fail(const std::string& why) const {
    std::size_t column = 1;
    for (std::size_t k = line_start_; k < i_ && k < s_.size(); ++k)
      if ((static_cast<unsigned char>(s_[k]) & 0xC0u) != 0x80u) ++column;
    throw InputError(file_ + ":" + std::to_string(line_) + ":" + std::to_string(column) + ": " + why);
  }

  std::string_view s_;
  const std::string& file_;
  std::size_t i_ = 0, line_start_ = 0;
  int line_ = 1;
  Mode mode_ = Mode::key;
  bool started_ = false;      ///< the current top-level line has begun a statement
  bool array_table_ = false;  ///< the header being read is [[…]]
  int header_depth_ = 0;      ///< depth of the table the last header opened
  int key_base_ = 0;          ///< depth of the table a key being read belongs to
  int dots_ = 0;              ///< dots so far in that key (or header)
  int value_depth_ = 0;       ///< depth of the table a value being read belongs to
  std::vector<Frame> frames_; ///< open arrays and inline tables
  std::size_t opened_ = std::string_view::npos;  ///< where the last array or inline table of a value opened
};

}  // namespace

void check_toml_text(std::string_view text, const std::string& file) { Scanner(text, file).run(); }

toml::table parse_toml(std::string_view text, const std::string& file) {
  check_toml_text(text, file);
  try {
    return toml::parse(text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    const toml::source_position& b = e.source().begin;
    throw InputError(file + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": " +
                     std::string(e.description()));
  }
}

std::string read_toml_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the file");
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxTomlBytes)
      throw InputError(file.string() + ": larger than " + std::to_string(kMaxTomlBytes >> 20) + " MiB, the limit for a TOML file");
  }
  if (in.bad()) throw InputError(file.string() + ": cannot read the file");
  return text;
}

}  // namespace vitrail
