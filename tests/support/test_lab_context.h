// The LabContext tests hand a lab: this process's data paths (assets found beside the build or in
// the source tree), no thread pool, no profiler, and a clock that never moves.
#pragma once

#include "core/data_paths.h"
#include "labs/lab_context.h"

namespace cglab {

inline LabContext test_lab_context() {
  LabContext context;
  context.paths = data_paths();
  context.now = [] { return 0.0; };
  return context;
}

}  // namespace cglab
