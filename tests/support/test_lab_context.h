// The LabContext tests hand a lab: this process's data paths (assets found beside the build or in
// the source tree), no thread pool (or the one given), no profiler, and a clock that never moves.
#pragma once

#include <string>

#include "core/data_paths.h"
#include "core/json.h"
#include "labs/lab_context.h"
#include "labs/lab_model.h"

namespace cglab {

inline LabContext test_lab_context(ThreadPool* pool = nullptr) {
  LabContext context;
  context.paths = data_paths();
  context.pool = pool;
  context.now = [] { return 0.0; };
  return context;
}

// The model's dump members as one JSON object, as the dumps write them.
inline std::string inspected_json(const LabModel& model) {
  JsonWriter json;
  json.begin_object();
  model.inspect(json);
  json.end_object();
  return json.str();
}

}  // namespace cglab
