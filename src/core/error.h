// Errors that reach the user. An InputError names the file and the physical 1-based line where the
// input was wrong; the app prints it as `cglab: FILE:LINE: message` and exits 1 (docs/reference.md).
// Line 0 means the file as a whole and prints as `cglab: FILE: message`. What an input said is
// echoed escaped (docs/hardening.md): a message is one line of printable text, whatever bytes
// the input held.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace cglab {

// `text` with every byte that is not printable ASCII or part of a well-formed UTF-8 character
// (control characters, ESC, DEL, stray or overlong UTF-8 bytes) written as \xNN, and so are the
// bytes of the UTF-8 characters that would reorder, hide or break the line around them: C1
// controls (U+0080…U+009F), the bidirectional marks, embeddings, overrides and isolates (U+061C,
// U+200E, U+200F, U+202A…U+202E, U+2066…U+2069) and the line and paragraph separators (U+2028,
// U+2029). Idempotent.
std::string escape_for_message(std::string_view text);

// The one way a message quotes what an input said: 'TOKEN', cut to its first 40 bytes (at a
// character boundary; "…" and the token's size mark a cut, `'1111…' (1048576 bytes)`) and escaped
// as escape_for_message does, so that a megabyte of junk makes a one-line message.
std::string quote_token(std::string_view token);

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  InputError(std::string file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  // Escaped, like what().
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace cglab
