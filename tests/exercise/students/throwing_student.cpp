// A raster library in C++ whose scan_convert_triangle throws, for the exercise tests: the child
// process reports the exception (what()), the case fails, and grading goes on.
#include <cglab/exercise.h>

#include <stdexcept>

namespace {

cglab_status scan_convert_triangle(cglab_frame_buffer*, const cglab_vertex vertices[3]) {
  throw std::runtime_error("vertex " + std::to_string(vertices[0].x) + " is not what I expected");
}

const cglab_raster_table table = {scan_convert_triangle};

}  // namespace

extern "C" CGLAB_EXPORT const cglab_raster_table* cglab_raster_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : nullptr;
}
