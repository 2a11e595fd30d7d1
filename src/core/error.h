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
// (control characters, ESC, DEL, stray or overlong UTF-8 bytes) written as \xNN. Idempotent.
std::string escape_for_message(std::string_view text);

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
