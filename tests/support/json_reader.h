// Test helper: a small strict JSON reader, enough to check the `cglab rotations dump` output
// against its contract (objects, arrays, numbers, strings, true/false/null). Throws
// std::runtime_error on malformed input, so a broken dump fails the test instead of passing
// silently.
#pragma once

#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cglab::testing {

struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;

  const Json& operator[](const std::string& key) const {
    const auto it = object.find(key);
    if (type != Type::Object || it == object.end()) throw std::runtime_error("no key '" + key + "'");
    return it->second;
  }
  const Json& operator[](std::size_t i) const {
    if (type != Type::Array || i >= array.size()) throw std::runtime_error("no element " + std::to_string(i));
    return array[i];
  }
  bool has(const std::string& key) const { return type == Type::Object && object.count(key) > 0; }
  std::size_t size() const { return type == Type::Array ? array.size() : object.size(); }
};

class JsonParser {
 public:
  static Json parse(const std::string& text) {
    JsonParser p(text);
    Json value = p.value();
    p.skip_space();
    if (p.at_ != text.size()) p.fail("trailing characters");
    return value;
  }

 private:
  explicit JsonParser(const std::string& text) : s_(text) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(at_));
  }
  void skip_space() {
    while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\n' || s_[at_] == '\r' || s_[at_] == '\t')) ++at_;
  }
  bool consume(char c) {
    skip_space();
    if (at_ < s_.size() && s_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c)) fail(std::string("expected '") + c + "'");
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(at_, w.size(), w) != 0) return false;
    at_ += w.size();
    return true;
  }
  std::string string_body() {
    expect('"');
    std::string out;
    while (at_ < s_.size() && s_[at_] != '"') {
      if (s_[at_] == '\\') {
        if (++at_ >= s_.size()) fail("bad escape");
        const char e = s_[at_];
        out += e == 'n' ? '\n' : e == 't' ? '\t' : e;  // enough for the dumps (no \u escapes there)
      } else {
        out += s_[at_];
      }
      ++at_;
    }
    if (at_ >= s_.size()) fail("unterminated string");
    ++at_;
    return out;
  }
  Json value() {
    skip_space();
    if (at_ >= s_.size()) fail("unexpected end");
    Json v;
    const char c = s_[at_];
    if (c == '{') {
      v.type = Json::Type::Object;
      ++at_;
      if (consume('}')) return v;
      do {
        skip_space();
        std::string key = string_body();
        expect(':');
        v.object[key] = value();
      } while (consume(','));
      expect('}');
    } else if (c == '[') {
      v.type = Json::Type::Array;
      ++at_;
      if (consume(']')) return v;
      do v.array.push_back(value());
      while (consume(','));
      expect(']');
    } else if (c == '"') {
      v.type = Json::Type::String;
      v.string = string_body();
    } else if (literal("true") || literal("false")) {
      v.type = Json::Type::Bool;
      v.boolean = s_[at_ - 1] == 'e' && s_[at_ - 2] == 'u';
    } else if (literal("null")) {
      v.type = Json::Type::Null;
    } else {
      char* end = nullptr;
      v.type = Json::Type::Number;
      v.number = std::strtod(s_.c_str() + at_, &end);
      if (end == s_.c_str() + at_) fail("bad value");
      at_ = static_cast<std::size_t>(end - s_.c_str());
    }
    return v;
  }

  const std::string& s_;
  std::size_t at_ = 0;
};

}  // namespace cglab::testing
