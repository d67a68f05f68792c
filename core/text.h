#pragma once
// Small text helpers shared by the parsers: number parsing with whole-field checks, and the
// "did you mean" suggestion for misspelt names.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vitrail {

/// Parses the whole of `text` as a finite double (leading/trailing blanks allowed); nullopt otherwise.
std::optional<double> parse_double(std::string_view text);
/// Parses the whole of `text` as an integer; nullopt otherwise.
std::optional<long long> parse_int(std::string_view text);
/// `text` without leading and trailing blanks.
std::string_view trim(std::string_view text);
/// The comma-separated fields of one CSV line, each trimmed (no quoting: callers reject '"').
std::vector<std::string_view> split_csv_line(std::string_view line);
/// `v` with a fixed number of decimals ("%.*f").
std::string fixed(double v, int decimals);
/// The shortest text that reads back as exactly `v` (std::to_chars): for values a later run reads
/// again, such as a shard's series for the merge.
std::string round_trip(double v);
/// `text` cut to at most `max_bytes` bytes (on a UTF-8 boundary) with "...(N bytes)" appended when
/// cut: the user's text echoed in a one-line message stays short.
std::string clip_for_message(std::string_view text, std::size_t max_bytes = 120);
/// Levenshtein distance (insert, delete, substitute cost 1), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `name` if it is close enough to be a plausible typo, else nullopt.
/// Linear in the input: candidates whose length alone rules them out are skipped, and a name over
/// 256 bytes gets no suggestion.
std::optional<std::string> closest_match(std::string_view name, std::span<const std::string> candidates);
/// " (did you mean 'x'?)" for the closest candidate, or "" when none is close.
std::string did_you_mean(std::string_view name, std::span<const std::string> candidates);

}  // namespace vitrail
