#pragma once
// The one CSV reader and writer of vitrail (RFC 4180).
//
// Reading: fields separated by commas; a field may be quoted ("a, b", "say ""hi"""), and a quoted
// field may hold commas, quotes and line breaks; records end with LF or CRLF; a UTF-8 byte-order mark
// at the start is skipped. Unquoted fields are trimmed of blanks (spaces, tabs); quoted ones are kept
// as written. Blank lines are skipped, and so are lines starting with the comment character when one
// is set. A record longer than `max_record_bytes` is refused (a file without line breaks, such as
// /dev/zero, must not fill the memory), as is a NUL byte or an unterminated quote. Every error is an
// InputError "SOURCE:LINE: why".
//
// Columns are looked up by header name (`CsvHeader`): a duplicated, empty or missing column is an
// InputError naming the file, the line and the column.
//
// Writing: `csv_field` quotes a field only when it must (a comma, quote, CR, LF, or a leading or
// trailing blank), doubling the quotes inside; `csv_row` joins fields and ends the record with "\n"
// (the files vitrail writes use LF; the reader accepts both).
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <istream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vitrail {

struct CsvOptions {
  std::size_t max_record_bytes = std::size_t{1} << 20;  ///< 1 MiB per record
  char comment = '\0';                                    ///< '\0': no comment lines
};

/// A human-readable size for the messages about limits ("1 MiB", "4096 bytes").
std::string byte_size_text(std::size_t bytes);

class CsvReader {
public:
  /// Reads records from `in`; `source` names it in messages (usually the file's path).
  CsvReader(std::istream& in, std::string source, CsvOptions options = {});
  /// Opens `path`; InputError "PATH: cannot open the WHAT (reason)" when it cannot be read (a
  /// directory included).
  static CsvReader open(const std::filesystem::path& path, std::string_view what, CsvOptions options = {});
  CsvReader(CsvReader&&) noexcept;
  CsvReader& operator=(CsvReader&&) noexcept;
  ~CsvReader();

  /// The next record's fields; false at the end of the input.
  bool next(std::vector<std::string>& fields);
  /// The line on which the last record returned by next() starts (1-based).
  std::size_t line() const { return record_line_; }
  const std::string& source() const { return source_; }
  /// "SOURCE:LINE" of the last record.
  std::string where() const;

private:
  std::unique_ptr<std::istream> owned_;
  std::istream* in_;
  std::string source_;
  CsvOptions options_;
  std::size_t line_ = 1, record_line_ = 0;
  bool first_ = true;
};

/// The header row of a CSV file: column names to indices.
class CsvHeader {
public:
  CsvHeader() = default;
  /// `where` is "SOURCE:LINE" of the header; InputError for an empty or duplicated name.
  CsvHeader(std::vector<std::string> names, std::string where);
  std::optional<std::size_t> find(std::string_view name) const;
  /// The column's index; InputError "WHERE: the header lacks the column 'NAME'" when absent.
  std::size_t require(std::string_view name) const;
  const std::vector<std::string>& names() const { return names_; }
  std::size_t size() const { return names_.size(); }
  bool empty() const { return names_.empty(); }

private:
  std::vector<std::string> names_;
  std::string where_;
};

/// `field` as one RFC 4180 field: quoted (quotes doubled) only when it must be.
std::string csv_field(std::string_view field);
/// The fields joined by commas, each through csv_field, ending with "\n".
std::string csv_row(std::span<const std::string> fields);
std::string csv_row(std::initializer_list<std::string_view> fields);

/// The fields of one line that is already split off (a line-based format such as EPW, or a table
/// read line by line): RFC 4180 quoting ("" for a quote inside), fields kept as written (not trimmed),
/// an empty line is one empty field. InputError "WHERE: unterminated quote".
std::vector<std::string> csv_split_line(std::string_view line, const std::string& where);

/// std::getline with a cap: reads one line (LF or CRLF, the CR dropped) into `line`; false at the
/// end of the input. A line over `max_bytes` is an InputError "WHERE:LINE: the line is longer than
/// the limit of …". For the line-based formats that are not CSV (OBJ, scripts).
bool read_bounded_line(std::istream& in, std::string& line, std::size_t max_bytes, const std::string& source,
                       std::size_t line_no);

}  // namespace vitrail
