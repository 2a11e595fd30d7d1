// Errors that reach the user. An InputError names the file and the physical 1-based line where the
// input was wrong; the app prints it as `cglab: FILE:LINE: message` and exits 1 (CONTRACTS.md).
#pragma once

#include <stdexcept>
#include <string>

namespace cglab {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  InputError(std::string file, int line, const std::string& message)
      : Error(file + ":" + std::to_string(line) + ": " + message), file_(std::move(file)), line_(line), message_(message) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace cglab
