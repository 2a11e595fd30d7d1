// See raytrace_image.h.
#include "labs/raytrace/model/raytrace_image.h"

#include <algorithm>
#include <cmath>

namespace cglab {

using raytrace::to_byte;

std::array<std::uint8_t, 3> object_id_color(std::uint32_t id) {
  if (id == 0) return {0, 0, 0};
  std::uint32_t h = id * 2654435761u;
  h ^= h >> 15;
  return {static_cast<std::uint8_t>(64 + (h & 0xBF)), static_cast<std::uint8_t>(64 + ((h >> 8) & 0xBF)),
          static_cast<std::uint8_t>(64 + ((h >> 16) & 0xBF))};
}

double depth_shade(double distance, double nearest, double farthest) {
  if (!(farthest > nearest)) return 1.0;
  return 0.15 + 0.85 * (1 / distance - 1 / farthest) / (1 / nearest - 1 / farthest);
}

std::vector<std::uint8_t> raytrace_image(const raytrace::Frame& frame, RaytraceImageView view) {
  const int w = frame.width, h = frame.height;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0);
  // The depth view spans the hits in view, nearest to farthest (depth_shade).
  float near = INFINITY, far = 0;
  if (view == RaytraceImageView::depth)
    for (std::size_t k = 0; k < frame.depth.size(); ++k)
      if (frame.samples[k] && std::isfinite(frame.depth[k]) && frame.depth[k] > 0)
        near = std::min(near, frame.depth[k]), far = std::max(far, frame.depth[k]);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = frame.index(i, j);
      std::uint8_t* p = &pixels[k * 3];
      if (!frame.samples[k]) {
        const std::uint8_t g = ((i / 8 + j / 8) % 2) ? 40 : 52;  // not rendered yet
        p[0] = p[1] = p[2] = g;
        continue;
      }
      switch (view) {
        case RaytraceImageView::color: {
          const Vec3d c = frame.color(i, j);
          p[0] = to_byte(c.x), p[1] = to_byte(c.y), p[2] = to_byte(c.z);
          break;
        }
        case RaytraceImageView::ids: {
          const auto c = object_id_color(frame.ids[k]);
          p[0] = c[0], p[1] = c[1], p[2] = c[2];
          break;
        }
        case RaytraceImageView::normals: {
          const Vec3f n = frame.normals[k];
          if (length_squared(n) > 0)
            p[0] = to_byte(0.5 * (n.x + 1)), p[1] = to_byte(0.5 * (n.y + 1)), p[2] = to_byte(0.5 * (n.z + 1));
          break;
        }
        case RaytraceImageView::depth: {
          const float d = frame.depth[k];
          if (std::isfinite(d) && d > 0) p[0] = p[1] = p[2] = to_byte(depth_shade(d, near, far));
          break;
        }
      }
    }
  return pixels;
}

}  // namespace cglab
