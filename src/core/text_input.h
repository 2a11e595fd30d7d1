// Line-oriented reading of the hand-written input files (scenes, NFF, curves, particle configs,
// state CSV, replays): `#` comments, blank lines skipped, physical 1-based line numbers kept, and
// strict number parsing (C strtod syntax; nan, inf and overflow refused) with FILE:LINE errors.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace cglab {

// Parses a whole token as a finite double; nullopt for anything else (trailing junk, nan, inf,
// overflow, empty).
std::optional<double> parse_double(std::string_view token);
// Parses a whole token as a decimal integer in [min, max]; nullopt otherwise.
std::optional<long long> parse_integer(std::string_view token, long long min, long long max);

// With no separator: the whitespace-separated words. With a separator (',' for CSV and X,Y,Z
// values): the fields between separators, each trimmed of surrounding whitespace, empty fields
// kept ("1,,2" is three fields, the middle one empty); a blank text has no fields.
std::vector<std::string_view> split_tokens(std::string_view text, char separator = 0);

struct InputLine {
  int number = 0;                        // physical, 1-based
  std::string text;                      // without the comment and trailing whitespace
  std::vector<std::string> tokens;
};

class TextInput {
 public:
  // Reads the whole file; throws InputError(path, 0, ...) if it cannot be opened. A file over
  // max_bytes is refused rather than read (hand-written inputs are small; a 2 GiB "scene" is a
  // mistake). The comment character may be disabled with '\0' (for CSV with no comments).
  static TextInput open(const std::string& path, std::size_t max_bytes = std::size_t(1) << 30, char comment = '#');
  static TextInput from_string(std::string name, std::string contents, char comment = '#');

  const std::string& name() const { return name_; }
  // The next non-blank, non-comment line, or nullopt at end of file.
  std::optional<InputLine> next(char separator = 0);

  // Errors at a line of this file.
  [[noreturn]] void fail(int line, const std::string& message) const;
  double number(const InputLine& line, std::size_t index, const char* what) const;
  long long integer(const InputLine& line, std::size_t index, const char* what, long long min, long long max) const;

 private:
  TextInput(std::string name, std::string contents, char comment);
  std::string name_;
  std::string contents_;
  std::size_t position_ = 0;
  int line_number_ = 0;
  char comment_;
};

}  // namespace cglab
