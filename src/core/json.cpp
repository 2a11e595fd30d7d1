// JSON writer (see json.h).
#include "core/json.h"

#include <cstdio>

#include "core/controls.h"

namespace cglab {

std::string json_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out;
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  out_ += "{";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  out_ += "}";
  first_.pop_back();
  return *this;
}
JsonWriter& JsonWriter::begin_array() {
  separate();
  out_ += "[";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  out_ += "]";
  first_.pop_back();
  return *this;
}
JsonWriter& JsonWriter::key(std::string_view k) {
  separate();
  out_.push_back('"');
  out_.append(json_escape(k));
  out_.append("\":");
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::value(double v) {
  separate();
  out_ += std::isfinite(v) ? format_number(v) : "null";
  return *this;
}
JsonWriter& JsonWriter::value(long long v) {
  separate();
  out_ += std::to_string(v);
  return *this;
}
JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::null() {
  separate();
  out_ += "null";
  return *this;
}
JsonWriter& JsonWriter::value(std::string_view v) {
  separate();
  out_.push_back('"');
  out_.append(json_escape(v));
  out_.push_back('"');
  return *this;
}
JsonWriter& JsonWriter::value(const Vec3d& v) { return begin_array().value(v.x).value(v.y).value(v.z).end_array(); }
JsonWriter& JsonWriter::value(const Mat4d& m) {
  begin_array();
  for (int r = 0; r < 4; ++r) {
    begin_array();
    for (int k = 0; k < 4; ++k) value(m(r, k));
    end_array();
  }
  return end_array();
}
JsonWriter& JsonWriter::value(const Quatd& q) {
  return begin_array().value(q.w).value(q.x).value(q.y).value(q.z).end_array();
}
JsonWriter& JsonWriter::value(const std::vector<double>& v) {
  begin_array();
  for (double x : v) value(x);
  return end_array();
}

}  // namespace cglab
