// Line reading and strict number parsing for every input file (see text_input.h).
#include "core/text_input.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace cglab {

std::optional<double> parse_double(std::string_view token) {
  if (token.empty() || token.size() > 400) return std::nullopt;
  // Reject the non-numbers strtod accepts: nan, inf, infinity (any case), and hex floats are fine
  // per C but surprising; we accept only what the contract names (finite decimals as strtod reads).
  for (char c : token) {
    if (c == 'n' || c == 'N' || c == 'i' || c == 'I') return std::nullopt;
  }
  // strtod needs a terminated string: a copy on the stack (no allocation per number).
  char copy[401];
  std::memcpy(copy, token.data(), token.size());
  copy[token.size()] = '\0';
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(copy, &end);
  if (end != copy + token.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  if (errno == ERANGE && std::abs(value) > 1.0) return std::nullopt;  // overflow; underflow to tiny is fine
  return value;
}

std::optional<long long> parse_integer(std::string_view token, long long min, long long max) {
  if (token.empty() || token.size() > 30) return std::nullopt;
  char copy[31];
  std::memcpy(copy, token.data(), token.size());
  copy[token.size()] = '\0';
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(copy, &end, 10);
  if (end != copy + token.size() || errno == ERANGE) return std::nullopt;
  if (value < min || value > max) return std::nullopt;
  return value;
}

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view field) {
  while (!field.empty() && is_space(field.front())) field.remove_prefix(1);
  while (!field.empty() && is_space(field.back())) field.remove_suffix(1);
  return field;
}

// split_tokens into `tokens`, stopping once it holds more than `max_tokens` (the caller refuses).
void split_into(std::string_view text, char separator, std::vector<std::string_view>& tokens, std::size_t max_tokens) {
  tokens.clear();
  if (separator) {
    // Fields: every separator counts, so an empty field stays an (empty) token and is refused by
    // whoever expects a value there, rather than silently shifting the fields after it.
    if (trim(text).empty()) return;
    std::size_t start = 0;
    for (;;) {
      const std::size_t end = text.find(separator, start);
      tokens.push_back(trim(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
      if (end == std::string_view::npos || tokens.size() > max_tokens) break;
      start = end + 1;
    }
    return;
  }
  std::size_t i = 0;
  while (i < text.size() && tokens.size() <= max_tokens) {
    while (i < text.size() && is_space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
}

constexpr std::size_t kReadChunk = std::size_t(64) << 10;
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

std::vector<std::string_view> split_tokens(std::string_view text, char separator) {
  std::vector<std::string_view> tokens;
  split_into(text, separator, tokens, std::numeric_limits<std::size_t>::max());
  return tokens;
}

TextInput::TextInput(std::string name, const TextLimits& limits) : name_(std::move(name)), limits_(limits) {}

TextInput TextInput::open(const std::string& path, const TextLimits& limits) {
  InputFile file = InputFile::open(path, limits.stdin_mode, limits.links);
  if (file.size() && *file.size() > limits.max_bytes)
    throw InputError(file.name(), 0,
                     "file is too large (" + std::to_string(*file.size()) +
                         " bytes; the limit for this kind of file is " + std::to_string(limits.max_bytes) + ")");
  TextInput input(file.name(), limits);
  input.file_.emplace(std::move(file));
  return input;
}

TextInput TextInput::open(const std::string& path, std::size_t max_bytes, char comment) {
  TextLimits limits;
  limits.max_bytes = max_bytes;
  limits.comment = comment;
  return open(path, limits);
}

TextInput TextInput::from_string(std::string name, std::string contents, const TextLimits& limits) {
  TextInput input(std::move(name), limits);
  input.buffer_.assign(contents.begin(), contents.end());
  input.end_ = input.buffer_.size();
  input.at_end_of_file_ = true;
  return input;
}

TextInput TextInput::from_string(std::string name, std::string contents, char comment) {
  TextLimits limits;
  limits.comment = comment;
  return from_string(std::move(name), std::move(contents), limits);
}

bool TextInput::read_physical_line(std::string_view& raw) {
  const auto refuse_long_line = [&] {
    fail(line_number_ + 1,
         "line is longer than " + std::to_string(limits_.max_line_bytes) + " bytes (the limit for this kind of file)");
  };
  std::size_t scanned = begin_;  // no '\n' in buffer_[begin_, scanned)
  for (;;) {
    const char* data = buffer_.data();
    if (const void* newline = end_ > scanned ? std::memchr(data + scanned, '\n', end_ - scanned) : nullptr) {
      const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(newline) - data);
      raw = std::string_view(data + begin_, at - begin_);
      begin_ = at + 1;
      break;
    }
    scanned = end_;
    if (end_ - begin_ > limits_.max_line_bytes) refuse_long_line();  // before reading any more of it
    if (at_end_of_file_) {
      if (begin_ == end_) return false;
      raw = std::string_view(data + begin_, end_ - begin_);
      begin_ = end_;
      break;
    }
    // Keep the partial line, make room for a chunk (growing only for a long line), read.
    if (begin_ > 0) {
      std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
      scanned -= begin_, end_ -= begin_, begin_ = 0;
    }
    if (buffer_.size() - end_ < kReadChunk / 2) buffer_.resize(std::max(buffer_.size() * 2, end_ + kReadChunk));
    const std::size_t n = file_->read_some(buffer_.data() + end_, buffer_.size() - end_);
    if (n == 0) at_end_of_file_ = true;
    end_ += n;
    bytes_read_ += n;
    if (bytes_read_ > limits_.max_bytes)  // standard input, or a file that grew after it was opened
      fail(line_number_ + 1, "input is too large (more than " + std::to_string(limits_.max_bytes) +
                                 " bytes, the limit for this kind of file)");
  }
  if (raw.size() > limits_.max_line_bytes) refuse_long_line();
  ++line_number_;
  return true;
}

const InputLine* TextInput::next_line(bool split, char separator) {
  std::string_view raw;
  while (read_physical_line(raw)) {
    if (line_number_ == 1 && raw.substr(0, kByteOrderMark.size()) == kByteOrderMark)
      raw.remove_prefix(kByteOrderMark.size());
    if (std::memchr(raw.data(), '\0', raw.size())) fail(line_number_, "unexpected NUL byte (is this a text file?)");
    if (limits_.comment) {
      const auto hash = raw.find(limits_.comment);
      if (hash != std::string_view::npos) raw = raw.substr(0, hash);
    }
    while (!raw.empty() && is_space(raw.back())) raw.remove_suffix(1);
    line_.number = line_number_;
    line_.text = raw;
    line_.tokens.clear();
    if (!split) {
      if (trim(raw).empty()) continue;
      return &line_;
    }
    split_into(raw, separator, line_.tokens, limits_.max_tokens);
    if (line_.tokens.size() > limits_.max_tokens)
      fail(line_number_, "more than " + std::to_string(limits_.max_tokens) + (separator ? " fields" : " values") +
                             " on one line (the most this kind of file has on a line)");
    if (line_.tokens.empty()) continue;
    return &line_;
  }
  return nullptr;
}

const InputLine* TextInput::next(char separator) { return next_line(true, separator); }
const InputLine* TextInput::next_text() { return next_line(false, 0); }

void TextInput::fail(int line, const std::string& message) const { throw InputError(name_, line, message); }

double TextInput::number(const InputLine& line, std::size_t index, const char* what) const {
  if (index >= line.tokens.size()) fail(line.number, std::string("expected ") + what + ", found end of line");
  const auto value = parse_double(line.tokens[index]);
  if (!value)
    fail(line.number, std::string("expected ") + what + " (a finite number), found " + quote_token(line.tokens[index]));
  return *value;
}

long long TextInput::integer(const InputLine& line, std::size_t index, const char* what, long long min,
                             long long max) const {
  if (index >= line.tokens.size()) fail(line.number, std::string("expected ") + what + ", found end of line");
  const auto value = parse_integer(line.tokens[index], min, max);
  if (!value) {
    std::ostringstream os;
    os << "expected " << what << " (an integer from " << min << " to " << max << "), found "
       << quote_token(line.tokens[index]);
    fail(line.number, os.str());
  }
  return *value;
}

}  // namespace cglab
