#include "core/csv.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/error.h"
#include "core/text.h"

namespace vitrail {

std::string byte_size_text(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

CsvReader::CsvReader(std::istream& in, std::string source, CsvOptions options)
    : in_(&in), source_(std::move(source)), options_(options) {}

CsvReader::CsvReader(CsvReader&&) noexcept = default;
CsvReader& CsvReader::operator=(CsvReader&&) noexcept = default;
CsvReader::~CsvReader() = default;

CsvReader CsvReader::open(const std::filesystem::path& path, std::string_view what, CsvOptions options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string() + ": cannot open the " + std::string(what) + " (it is a directory)");
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file)
    throw InputError(path.string() + ": cannot open the " + std::string(what) + " (" + std::strerror(errno) + ")");
  CsvReader reader(*file, path.string(), options);
  reader.owned_ = std::move(file);
  return reader;
}

std::string CsvReader::where() const { return source_ + ":" + std::to_string(record_line_); }

bool CsvReader::next(std::vector<std::string>& fields) {
  std::streambuf& sb = *in_->rdbuf();
  constexpr int eof = std::char_traits<char>::eof();
  if (first_) {
    first_ = false;
    // A UTF-8 byte-order mark (EF BB BF) is not part of the first column's name.
    if (sb.sgetc() == 0xEF) {
      sb.sbumpc();
      if (sb.sbumpc() != 0xBB || sb.sbumpc() != 0xBF)
        throw InputError(source_ + ":1: the file starts with a broken UTF-8 byte-order mark");
    }
  }
  for (;;) {
    fields.clear();
    record_line_ = line_;
    const auto fail = [&](const std::string& why) { throw InputError(source_ + ":" + std::to_string(record_line_) + ": " + why); };
    std::string field;
    std::size_t bytes = 0;
    bool quoted = false;       // the current field started with a quote
    bool in_quotes = false;    // inside the quotes
    bool after_quote = false;  // the closing quote was seen
    int c = sb.sbumpc();
    if (c == eof) return false;
    if (options_.comment != '\0' && c == static_cast<unsigned char>(options_.comment)) {
      // A comment line: skipped up to its end, within the same cap.
      while (c != eof && c != '\n') {
        if (++bytes > options_.max_record_bytes)
          fail("the line is longer than the limit of " + byte_size_text(options_.max_record_bytes));
        c = sb.sbumpc();
      }
      ++line_;
      continue;
    }
    const auto end_field = [&] {
      fields.push_back(quoted ? std::move(field) : std::string(trim(field)));
      field.clear();
      quoted = in_quotes = after_quote = false;
    };
    for (;; c = sb.sbumpc()) {
      if (c != eof && (c != '\n' || in_quotes) && ++bytes > options_.max_record_bytes)  // the line break is not counted
        fail("the record is longer than the limit of " + byte_size_text(options_.max_record_bytes));
      if (c == 0) fail("the file holds a NUL byte (is it a text file?)");
      if (in_quotes) {
        if (c == eof) fail("a quoted field is not closed (a '\"' is missing)");
        if (c == '"') {
          if (sb.sgetc() == '"') {
            sb.sbumpc();
            ++bytes;
            field += '"';
          } else {
            in_quotes = false;
            after_quote = true;
          }
          continue;
        }
        if (c == '\n') ++line_;
        field += static_cast<char>(c);
        continue;
      }
      if (c == eof || c == '\n') {
        if (c == '\n') ++line_;
        if (!quoted && !field.empty() && field.back() == '\r') field.pop_back();
        if (fields.empty() && !quoted && trim(field).empty()) break;  // a blank line
        end_field();
        return true;
      }
      if (c == '\r' && after_quote) {
        if (sb.sgetc() != '\n' && sb.sgetc() != eof) fail("a carriage return follows a closing quote");
        continue;
      }
      if (c == ',') {
        end_field();
        continue;
      }
      if (after_quote) {
        if (c == ' ' || c == '\t') continue;
        fail("field " + std::to_string(fields.size() + 1) + ": text after a closing quote (write \"\" for a quote inside a quoted field)");
      }
      if (c == '"') {
        if (!trim(field).empty())
          fail("field " + std::to_string(fields.size() + 1) + ": a '\"' inside an unquoted field (quote the whole field)");
        field.clear();
        quoted = in_quotes = true;
        continue;
      }
      field += static_cast<char>(c);
    }
    if (c == eof) return false;
  }
}

CsvHeader::CsvHeader(std::vector<std::string> names, std::string where) : names_(std::move(names)), where_(std::move(where)) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i].empty()) throw InputError(where_ + ": column " + std::to_string(i + 1) + " of the header has no name");
    for (std::size_t j = 0; j < i; ++j)
      if (names_[j] == names_[i])
        throw InputError(where_ + ": column '" + clip_for_message(names_[i]) + "': the column appears twice (columns " +
                         std::to_string(j + 1) + " and " + std::to_string(i + 1) + ")");
  }
}

std::optional<std::size_t> CsvHeader::find(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

std::size_t CsvHeader::require(std::string_view name) const {
  const auto i = find(name);
  if (!i) throw InputError(where_ + ": the header lacks the column '" + std::string(name) + "'");
  return *i;
}

std::string csv_field(std::string_view field) {
  const bool must = field.find_first_of(",\"\r\n") != std::string_view::npos ||
                    (!field.empty() && (field.front() == ' ' || field.front() == '\t' || field.back() == ' ' || field.back() == '\t'));
  if (!must) return std::string(field);
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_row(std::span<const std::string> fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csv_field(fields[i]);
  }
  out += '\n';
  return out;
}

std::string csv_row(std::initializer_list<std::string_view> fields) {
  std::string out;
  bool first = true;
  for (std::string_view f : fields) {
    if (!first) out += ',';
    first = false;
    out += csv_field(f);
  }
  out += '\n';
  return out;
}

bool read_bounded_line(std::istream& in, std::string& line, std::size_t max_bytes, const std::string& source,
                       std::size_t line_no) {
  line.clear();
  std::streambuf& sb = *in.rdbuf();
  constexpr int eof = std::char_traits<char>::eof();
  int c = sb.sbumpc();
  if (c == eof) return false;
  for (; c != eof && c != '\n'; c = sb.sbumpc()) {
    if (line.size() >= max_bytes)
      throw InputError(source + ":" + std::to_string(line_no) + ": the line is longer than the limit of " + byte_size_text(max_bytes));
    line += static_cast<char>(c);
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::vector<std::string> csv_split_line(std::string_view line, const std::string& where) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        fields.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      fields.emplace_back();
    } else {
      fields.back() += ch;
    }
  }
  if (quoted) throw InputError(where + ": unterminated quote");
  return fields;
}

}  // namespace vitrail
