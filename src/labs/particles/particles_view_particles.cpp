// ParticlesView's particles: the vertex arrays and GL draw calls (the reference), or the CPU splat
// layer (splat/splat_layer.h) and its composite onto the frame.
#include <algorithm>
#include <chrono>
#include <cstdint>

#include "labs/particles/particles_view.h"
#include "labs/particles/particles_view_support.h"

namespace cglab {

namespace {

// gl*Pointer's "pointer" into the bound buffer object: a byte offset.
const void* buffer_offset(std::size_t bytes) {
  return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(bytes));
}

}  // namespace

void ParticlesView::draw_particles(const Mat4d& view, LapTimer& timer) {
  gl::DebugGroup group("particles");
  const auto& s = model_.system().state();
  const auto& look = model_.appearance();
  const std::size_t n = s.size();
  if (n == 0) return;
  const std::vector<float>& tails = model_.tails();
  if (model_.splatting()) {
    splat_particles(view, timer);
    return;
  }
  // The arrays first (CPU), then the GL calls.
  model_.fill_colors(colors_);
  if (look.draw_mode == ParticlesModel::kBillboards) {
    // View-aligned: the camera's right and up axes are the first two rows of the view rotation.
    const Vec3d right{view(0, 0), view(0, 1), view(0, 2)}, up{view(1, 0), view(1, 1), view(1, 2)};
    const Vec3f r(right * (look.billboard_size / 2)), u(up * (look.billboard_size / 2));
    quads_.resize(20 * n);
    quad_colors_.resize(16 * n);
    const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f p(static_cast<float>(s.px[i]), static_cast<float>(s.py[i]), static_cast<float>(s.pz[i]));
      for (int k = 0; k < 4; ++k) {
        const Vec3f q = p + r * corner[k][0] + u * corner[k][1];
        float* out = &quads_[20 * i + 5 * static_cast<std::size_t>(k)];
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = 0.5f * (corner[k][0] + 1),
        out[4] = 0.5f * (corner[k][1] + 1);
        std::copy_n(&colors_[8 * i + 4], 4, &quad_colors_[16 * i + 4 * static_cast<std::size_t>(k)]);
      }
    }
  } else {
    lines_.resize(6 * n);
    for (std::size_t i = 0; i < n; ++i) {
      float* out = &lines_[6 * i];
      out[0] = tails[3 * i], out[1] = tails[3 * i + 1], out[2] = tails[3 * i + 2];
      out[3] = static_cast<float>(s.px[i]), out[4] = static_cast<float>(s.py[i]), out[5] = static_cast<float>(s.pz[i]);
    }
  }
  timer.lap("fill", false);

  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_LINE_BIT | GL_POINT_BIT | GL_TEXTURE_BIT);
  glDisable(GL_LIGHTING);
  if (look.blending) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);  // additive: dense streams glow
    glDepthMask(GL_FALSE);              // particles do not hide each other, only the scene hides them
  } else {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  if (look.draw_mode == ParticlesModel::kBillboards) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, sprite_texture_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    stream(buffers_[2], quads_.data(), quads_.size() * sizeof(float));
    glVertexPointer(3, GL_FLOAT, 5 * sizeof(float), buffer_offset(0));
    glTexCoordPointer(2, GL_FLOAT, 5 * sizeof(float), buffer_offset(3 * sizeof(float)));
    stream(buffers_[1], quad_colors_.data(), quad_colors_.size());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, buffer_offset(0));
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(4 * n));
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glBindTexture(GL_TEXTURE_2D, 0);
  } else {
    // Each gl*Pointer call captures the buffer bound at that moment.
    const bool heads_only = look.draw_mode == ParticlesModel::kPoints;
    stream(buffers_[0], lines_.data(), lines_.size() * sizeof(float));
    glVertexPointer(3, GL_FLOAT, heads_only ? 6 * sizeof(float) : 0, buffer_offset(heads_only ? 3 * sizeof(float) : 0));
    stream(buffers_[1], colors_.data(), colors_.size());
    glColorPointer(4, GL_UNSIGNED_BYTE, heads_only ? 8 : 0, buffer_offset(heads_only ? 4 : 0));
    if (heads_only) {
      glPointSize(static_cast<float>(look.point_size));
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
    } else {
      glLineWidth(static_cast<float>(look.point_size) * 0.6f);
      glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(2 * n));
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopAttrib();
  model_.report_drawn({false, 0});
  timer.add("splat", 0);
  timer.lap("particles");
}

// The CPU splat path (splat/splat_layer.h): GL's depth after the scene, the particles rasterised into the
// layer, the layer added onto the frame.
void ParticlesView::splat_particles(const Mat4d& view, LapTimer& timer) {
  const auto& s = model_.system().state();
  const auto& look = model_.appearance();
  model_.fill_colors(colors_);
  timer.lap("fill", false);
  const int w = viewport_w_, h = viewport_h_;
  splat_.begin(w, h, model_.camera().projection_matrix(w, h) * view, model_.system().threads());
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, splat_.depth());
  glPopClientAttrib();
  const auto start = std::chrono::steady_clock::now();
  // The simulation's worker threads draw the bands (the lab runs one set of threads), as many as
  // the update runs on: the shared pool may hold more, grown by another lab or an earlier setting.
  ThreadPool* pool = model_.pool();
  if (look.draw_mode == ParticlesModel::kBillboards) {
    const Vec3d right{view(0, 0), view(0, 1), view(0, 2)}, up{view(1, 0), view(1, 1), view(1, 2)};
    splat_.sprites(s, colors_, right, up, look.billboard_size, sprite_mips_, pool);
  } else if (look.draw_mode == ParticlesModel::kPoints) {
    splat_.points(s, colors_, static_cast<float>(look.point_size), pool);
  } else {
    splat_.lines(model_.tails(), s, colors_, static_cast<float>(look.point_size) * 0.6f, pool);
  }
  timer.add("splat", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  model_.report_drawn({true, splat_.fragments()});
  composite_layer();
  timer.lap("particles");
}

// Adds the splat layer onto the frame: one texture upload, then textured quads over the runs of
// touched tiles with glBlendFunc(GL_ONE, GL_ONE) (the layer holds colour·alpha already).
void ParticlesView::composite_layer() {
  const int w = splat_.width(), h = splat_.height();
  if (w == 0 || h == 0) return;
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_TEXTURE_BIT);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT | GL_CLIENT_VERTEX_ARRAY_BIT);
  if (!layer_texture_) glGenTextures(1, &layer_texture_);
  glBindTexture(GL_TEXTURE_2D, layer_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  if (w != layer_w_ || h != layer_h_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, splat_.pixels());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    layer_w_ = w, layer_h_ = h;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, splat_.pixels());
  }
  // One quad per horizontal run of touched tiles: (x, y, u, v) per corner, in pixels and texels.
  tile_quads_.clear();
  const float tile = SplatLayer::kTile, fw = static_cast<float>(w), fh = static_cast<float>(h);
  for (int ty = 0; ty < splat_.tiles_y(); ++ty)
    for (int tx = 0; tx < splat_.tiles_x();) {
      if (!splat_.tile_touched(tx, ty)) {
        ++tx;
        continue;
      }
      const int run = tx;
      while (tx < splat_.tiles_x() && splat_.tile_touched(tx, ty)) ++tx;
      const float x0 = static_cast<float>(run) * tile, x1 = std::min(fw, static_cast<float>(tx) * tile);
      const float y0 = static_cast<float>(ty) * tile, y1 = std::min(fh, static_cast<float>(ty + 1) * tile);
      for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x1, y1}, std::pair{x0, y1}}) {
        tile_quads_.insert(tile_quads_.end(), {x, y, x / fw, y / fh});
      }
    }
  if (!tile_quads_.empty()) {
    const gl::PixelProjection pixels(w, h);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 4 * sizeof(float), tile_quads_.data());
    glTexCoordPointer(2, GL_FLOAT, 4 * sizeof(float), tile_quads_.data() + 2);
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(tile_quads_.size() / 4));
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glPopClientAttrib();
  glPopAttrib();
}

// Copies `bytes` into the buffer object (growing it only when needed) and leaves it bound to
// GL_ARRAY_BUFFER for the next gl*Pointer call.
void ParticlesView::stream(StreamBuffer& buffer, const void* data, std::size_t bytes) {
  if (!buffer.name) glGenBuffers(1, &buffer.name);
  glBindBuffer(GL_ARRAY_BUFFER, buffer.name);
  if (bytes > buffer.capacity) {
    buffer.capacity = bytes + bytes / 4;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(buffer.capacity), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}

}  // namespace cglab
