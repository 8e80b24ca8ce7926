#pragma once
// Small text helpers shared by the readers: strict number parsing and byte cleaning.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace candide {

// Whitespace-separated tokens of a line.
std::vector<std::string_view> split_tokens(std::string_view line);

// Strict parses: the whole token must be a number (no trailing junk, finite for doubles).
std::optional<long> parse_int(std::string_view token);
std::optional<double> parse_double(std::string_view token);

// Returns valid UTF-8: bytes that are not part of a valid UTF-8 sequence are read as
// Latin-1 (the Candide file's comments were written in Latin-1 by some versions).
std::string to_utf8(std::string_view bytes);

// `text` without a UTF-8 byte-order mark at its start (Windows editors write one).
std::string_view without_bom(std::string_view text);

// Trim spaces, tabs and carriage returns at both ends.
std::string_view trim(std::string_view s);

// "1 frame", "0 frames", "2 frames": a count and its noun (a regular plural), as sentences say it.
std::string counted(long n, const std::string& noun);

}  // namespace candide
