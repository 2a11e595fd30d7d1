// A small strict JSON reader for tests: parses the text `cglab homework --json` prints into a tree
// so the tests can check keys and numbers (the project itself only writes JSON). Throws
// std::runtime_error on anything that is not one complete JSON value.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cglab::test {

struct JsonValue {
  using Array = std::vector<JsonValue>;
  using Object = std::map<std::string, JsonValue>;
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> v;

  bool is_number() const { return std::holds_alternative<double>(v); }
  double number() const { return std::get<double>(v); }
  const Array& array() const { return std::get<Array>(v); }
  const Object& object() const { return std::get<Object>(v); }
  const JsonValue& operator[](std::size_t i) const { return array().at(i); }
  const JsonValue& operator[](const std::string& key) const { return object().at(key); }
};

JsonValue parse_json(std::string_view text);

}  // namespace cglab::test
