// Line-oriented reading of the hand-written input files (scenes, NFF, curves, particle configs,
// state CSV, replays): `#` comments, blank lines skipped, physical 1-based line numbers kept, and
// strict number parsing (C strtod syntax; nan, inf and overflow refused) with FILE:LINE errors.
// Streaming (docs/hardening.md): the file is read in chunks and only the current line is held, so
// memory follows a line's length, never the file's; every line and its token count are bounded
// (TextLimits) and checked as the line is read, before anything else is built from it. Tokens
// are views into the line: no allocation per token. A UTF-8 byte-order mark at the start of a
// file is skipped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"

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

// What one kind of file may hold. A line or a file beyond these is refused with its FILE:LINE
// before anything is built from it.
struct TextLimits {
  std::size_t max_bytes = std::size_t(1) << 30;                      // the whole file
  std::size_t max_line_bytes = std::size_t(1) << 20;                 // one physical line, comment included
  std::size_t max_tokens = std::numeric_limits<std::size_t>::max();  // tokens of one line
  char comment = '#';                                                // '\0': no comments (CSV)
  InputFile::Stdin stdin_mode = InputFile::Stdin::refused;           // "-" reads standard input
  InputFile::Links links = InputFile::Links::followed;               // a symbolic link at the path
};

struct InputLine {
  int number = 0;                        // physical, 1-based
  std::string_view text;                 // without the comment and trailing whitespace
  std::vector<std::string_view> tokens;  // views into text
};

class TextInput {
 public:
  // Opens a regular file (InputFile: FIFOs, directories and devices are refused) or, where the
  // limits allow it, "-" for standard input. A regular file over max_bytes is refused unread.
  static TextInput open(const std::string& path, const TextLimits& limits);
  static TextInput open(const std::string& path, std::size_t max_bytes = std::size_t(1) << 30, char comment = '#');
  static TextInput from_string(std::string name, std::string contents, const TextLimits& limits);
  static TextInput from_string(std::string name, std::string contents, char comment = '#');

  const std::string& name() const { return name_; }
  // The next non-blank, non-comment line split into tokens, or nullptr at end of file. The line
  // and its tokens stay valid until the next call to next() or next_text().
  const InputLine* next(char separator = 0);
  // As next(), without splitting: `tokens` is left empty (for readers that walk the text).
  const InputLine* next_text();

  // Errors at a line of this file.
  [[noreturn]] void fail(int line, const std::string& message) const;
  double number(const InputLine& line, std::size_t index, const char* what) const;
  long long integer(const InputLine& line, std::size_t index, const char* what, long long min, long long max) const;

 private:
  TextInput(std::string name, const TextLimits& limits);
  // The next physical line's raw bytes (without its '\n'), or false at end of file.
  bool read_physical_line(std::string_view& raw);
  const InputLine* next_line(bool split, char separator);

  std::string name_;
  TextLimits limits_;
  std::optional<InputFile> file_;    // absent for from_string
  std::vector<char> buffer_;         // holds the current line and what was read after it
  std::size_t begin_ = 0, end_ = 0;  // the unread bytes are buffer_[begin_, end_)
  std::uint64_t bytes_read_ = 0;
  bool at_end_of_file_ = false;
  int line_number_ = 0;
  InputLine line_;
};

}  // namespace cglab
