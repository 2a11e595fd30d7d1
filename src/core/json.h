// A small JSON writer for the machine-readable outputs (homework, dumps, stats, bench): numbers
// as %.17g so they round-trip, matrices as nested row-major arrays (docs/reference.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/math/mat.h"
#include "core/math/quat.h"

namespace cglab {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(double v);
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(std::size_t v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& null();
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& value(const Vec3d& v);
  JsonWriter& value(const Mat4d& m);  // nested row-major
  JsonWriter& value(const Quatd& q);  // [w, x, y, z]
  JsonWriter& value(const std::vector<double>& v);
  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

std::string json_escape(std::string_view s);

}  // namespace cglab
