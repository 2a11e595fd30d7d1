// Line reading and strict number parsing for every input file (see text_input.h).
#include "core/text_input.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace cglab {

std::optional<double> parse_double(std::string_view token) {
  if (token.empty() || token.size() > 400) return std::nullopt;
  // strtod needs a terminated string; tokens are short, so copy.
  std::string copy(token);
  // Reject the non-numbers strtod accepts: nan, inf, infinity (any case), and hex floats are fine
  // per C but surprising; we accept only what the contract names (finite decimals as strtod reads).
  for (char c : copy) {
    if (c == 'n' || c == 'N' || c == 'i' || c == 'I') return std::nullopt;
  }
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  if (errno == ERANGE && std::abs(value) > 1.0) return std::nullopt;  // overflow; underflow to tiny is fine
  return value;
}

std::optional<long long> parse_integer(std::string_view token, long long min, long long max) {
  if (token.empty() || token.size() > 30) return std::nullopt;
  std::string copy(token);
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(copy.c_str(), &end, 10);
  if (end != copy.c_str() + copy.size() || errno == ERANGE) return std::nullopt;
  if (value < min || value > max) return std::nullopt;
  return value;
}

std::vector<std::string_view> split_tokens(std::string_view text, char separator) {
  std::vector<std::string_view> tokens;
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
  auto trim = [&](std::string_view field) {
    while (!field.empty() && is_space(field.front())) field.remove_prefix(1);
    while (!field.empty() && is_space(field.back())) field.remove_suffix(1);
    return field;
  };
  if (separator) {
    // Fields: every separator counts, so an empty field stays an (empty) token and is refused by
    // whoever expects a value there, rather than silently shifting the fields after it.
    if (trim(text).empty()) return tokens;
    std::size_t start = 0;
    for (;;) {
      const std::size_t end = text.find(separator, start);
      tokens.push_back(trim(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
      if (end == std::string_view::npos) break;
      start = end + 1;
    }
    return tokens;
  }
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

TextInput::TextInput(std::string name, std::string contents, char comment)
    : name_(std::move(name)), contents_(std::move(contents)), comment_(comment) {}

TextInput TextInput::open(const std::string& path, std::size_t max_bytes, char comment) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw InputError(path, 0, "cannot read file");
  if (static_cast<std::size_t>(size) > max_bytes)
    throw InputError(path, 0, "file is too large (" + std::to_string(static_cast<long long>(size)) + " bytes)");
  in.seekg(0);
  std::string contents(static_cast<std::size_t>(size), '\0');
  in.read(contents.data(), size);
  if (!in) throw InputError(path, 0, "cannot read file");
  return TextInput(path, std::move(contents), comment);
}

TextInput TextInput::from_string(std::string name, std::string contents, char comment) {
  return TextInput(std::move(name), std::move(contents), comment);
}

std::optional<InputLine> TextInput::next(char separator) {
  while (position_ < contents_.size()) {
    std::size_t end = contents_.find('\n', position_);
    if (end == std::string::npos) end = contents_.size();
    std::string_view raw(contents_.data() + position_, end - position_);
    position_ = end + 1;
    ++line_number_;
    if (raw.find('\0') != std::string_view::npos) fail(line_number_, "unexpected NUL byte (is this a text file?)");
    if (comment_) {
      const auto hash = raw.find(comment_);
      if (hash != std::string_view::npos) raw = raw.substr(0, hash);
    }
    InputLine line;
    line.number = line_number_;
    line.text = std::string(raw);
    for (std::string_view token : split_tokens(line.text, separator)) line.tokens.emplace_back(token);
    if (line.tokens.empty()) continue;
    return line;
  }
  return std::nullopt;
}

void TextInput::fail(int line, const std::string& message) const { throw InputError(name_, line, message); }

double TextInput::number(const InputLine& line, std::size_t index, const char* what) const {
  if (index >= line.tokens.size()) fail(line.number, std::string("expected ") + what + ", found end of line");
  const auto value = parse_double(line.tokens[index]);
  if (!value) fail(line.number, std::string("expected ") + what + " (a finite number), found '" + std::string(line.tokens[index]) + "'");
  return *value;
}

long long TextInput::integer(const InputLine& line, std::size_t index, const char* what, long long min, long long max) const {
  if (index >= line.tokens.size()) fail(line.number, std::string("expected ") + what + ", found end of line");
  const auto value = parse_integer(line.tokens[index], min, max);
  if (!value) {
    std::ostringstream os;
    os << "expected " << what << " (an integer from " << min << " to " << max << "), found '" << line.tokens[index] << "'";
    fail(line.number, os.str());
  }
  return *value;
}

}  // namespace cglab
