// Recursive-descent JSON reader (see json_value.h).
#include "json_value.h"

#include <cstdlib>
#include <stdexcept>

namespace cglab::test {

namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  JsonValue document() {
    JsonValue value = parse_value();
    skip_space();
    if (i_ != s_.size()) fail("trailing characters");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  char peek() {
    skip_space();
    if (i_ >= s_.size()) fail("unexpected end");
    return s_[i_];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  bool literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }

  JsonValue parse_value() {
    const char c = peek();
    if (c == '{') return parse_object();
    if (c == '[') return parse_array();
    if (c == '"') return {parse_string()};
    if (literal("true")) return {true};
    if (literal("false")) return {false};
    if (literal("null")) return {nullptr};
    return {parse_number()};
  }
  JsonValue parse_object() {
    expect('{');
    JsonValue::Object object;
    if (peek() == '}') {
      ++i_;
      return {object};
    }
    for (;;) {
      if (peek() != '"') fail("expected a key");
      std::string key = parse_string();
      expect(':');
      if (!object.emplace(key, parse_value()).second) fail("duplicate key " + key);
      if (peek() == '}') {
        ++i_;
        return {object};
      }
      expect(',');
    }
  }
  JsonValue parse_array() {
    expect('[');
    JsonValue::Array array;
    if (peek() == ']') {
      ++i_;
      return {array};
    }
    for (;;) {
      array.push_back(parse_value());
      if (peek() == ']') {
        ++i_;
        return {array};
      }
      expect(',');
    }
  }
  std::string parse_string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        if (++i_ >= s_.size()) fail("bad escape");
        const char e = s_[i_];
        out += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;  // \uXXXX is not needed here
      } else {
        out += s_[i_];
      }
      ++i_;
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }
  double parse_number() {
    const std::string rest(s_.substr(i_, 64));
    char* end = nullptr;
    const double value = std::strtod(rest.c_str(), &end);
    if (end == rest.c_str()) fail("expected a value");
    const std::string_view token(rest.c_str(), static_cast<std::size_t>(end - rest.c_str()));
    if (token.find_first_of("nNiI") != std::string_view::npos) fail("not a JSON number");  // strtod accepts nan/inf
    i_ += token.size();
    return value;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

}  // namespace

JsonValue parse_json(std::string_view text) { return Parser(text).document(); }

}  // namespace cglab::test
