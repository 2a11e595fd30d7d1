// The written homework as a picture (`cglab homework --figure OUT.png`, and the
// homework lab's view): three panels, each the same view of the same world axes, drawn without GL
// (raster/sketch.h, i.e. Assignment 1's scan converter):
//   1. the triangle P0 P1 P2 and its normal n (questions 1–4);
//   2. the translation T (questions 5–6): the triangle before (gray), the arrow −P1 from P1 to the
//      origin, and the translated triangle P' with its normal;
//   3. the rotation R (questions 7–8): P' (gray), the turn by θ about y in the y = 0 plane from
//      P0' to the +z axis (an arc), and the rotated triangle P'' with its normal R·n.
// The view looks from the reader's side (from −x, +y, +z toward the origin, y up), so the normal
// "toward the reader" (+z, homework.h) comes out of the triangle toward the viewer; an eye marks
// where the reader is, beyond the +z axis. FigureOptions picks one panel alone, hides the normals
// or the axes, and turns the view (the lab's orbit); the defaults are the CLI's figure.
//
// Layout (fixed, so tests can re-derive any pixel): a W × H image holds N slots (N = 3, or 1 for
// one step alone), side by side in columns when min(W/N, H) ≥ min(W, H/N), else stacked in rows
// (slot 0 at the top). A slot of w × h pixels centred at pixel (cx, cy) (y from the bottom) shows
// world point p at (cx + s·u, cy + s·v), with (u, v) the first two coordinates of p − kFigureCenter
// in the view basis of gluLookAt(options.eye, origin, +y) (orthographic) and
// s = min(w, h) / options.span. Columns: slot j is [j·W/N, (j+1)·W/N) × [0, H), rows: [0, W) ×
// [H − (j+1)·H/N, H − j·H/N).
#pragma once

#include "core/image.h"
#include "core/math/vec.h"
#include "homework/homework.h"
#include "raster/frame_buffer.h"

namespace cglab::homework {

inline constexpr Vec3d kFigureEye{-0.55, 0.5, 1.0};
inline constexpr double kFigureSpan = 34;             // world units across a panel's shorter side
inline constexpr Vec3d kFigureCenter{4.2, 3.2, 0.7};  // shown at each panel's center
inline constexpr double kAxisLength = 16;
inline constexpr double kNormalLength = 7;  // the drawn normal: centroid + kNormalLength · n/|n|

// The legend (`cglab homework --help` describes it in words).
inline constexpr raster::Rgb8 kBackground{24, 26, 30};
inline constexpr raster::Rgb8 kTriangleColor{235, 160, 50};     // the triangle of the panel's step
inline constexpr raster::Rgb8 kEarlierColor{92, 94, 104};       // the triangle before the step
inline constexpr raster::Rgb8 kNormalColor{230, 60, 220};       // n, from the centroid
inline constexpr raster::Rgb8 kTranslationColor{250, 230, 60};  // T: −P1, from P1 to the origin
inline constexpr raster::Rgb8 kRotationColor{60, 220, 230};     // R: θ about y, P0' to +z
inline constexpr raster::Rgb8 kAxisColors[3] = {{220, 70, 60}, {70, 200, 80}, {80, 120, 255}};  // x, y, z

inline constexpr int kFigureWidth = 1200, kFigureHeight = 400;  // the default size
inline constexpr int kFigureMinWidth = 90, kFigureMinHeight = 30;

struct FigureOptions {
  int step = -1;              // -1: the three panels; 0, 1, 2: that panel alone, over the whole image
  bool normals = true;        // n from the centroid (and, in panel 1, the rejected candidate −n, dashed)
  bool axes = true;           // the world axes and the reader's eye
  Vec3d eye = kFigureEye;     // the view direction (orthographic: only the direction counts)
  double span = kFigureSpan;  // world units across a slot's shorter side
  bool operator==(const FigureOptions&) const = default;
};

// The figure for a solved homework in the frame buffer's order (row 0 at the bottom, what
// glDrawPixels reads). Throws cglab::Error for a size below kFigureMinWidth × kFigureMinHeight,
// a step outside −1…2 or a span that is not positive.
raster::FrameBuffer render_figure(const Solution& solution, int width, int height, const FigureOptions& options = {});

// The same as an image (row 0 at the top, as a PNG).
Image draw_figure(const Solution& solution, int width = kFigureWidth, int height = kFigureHeight,
                  const FigureOptions& options = {});

}  // namespace cglab::homework
