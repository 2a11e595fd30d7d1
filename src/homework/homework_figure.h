// The written homework as a picture (issue 18 item 5, `cglab homework --figure OUT.png`): three
// panels side by side, each the same view of the same world axes, drawn without GL
// (raster/sketch.h, i.e. Assignment 1's scan converter):
//   1. the triangle P0 P1 P2 and its normal n (questions 1–4);
//   2. the translation T (questions 5–6): the triangle before (gray), the arrow −P1 from P1 to the
//      origin, and the translated triangle P' with its normal;
//   3. the rotation R (questions 7–8): P' (gray), the turn by θ about y in the y = 0 plane from
//      P0' to the +z axis (an arc), and the rotated triangle P'' with its normal R·n.
// The view looks from the reader's side (from −x, +y, +z toward the origin, y up), so the normal
// "toward the reader" (+z, homework.h) comes out of the triangle toward the viewer; an eye marks
// where the reader is, beyond the +z axis.
//
// Layout (fixed, so tests can re-derive any pixel): in a W × H image, panel k (0, 1, 2) is the
// columns [k·W/3, (k+1)·W/3); with (u, v) the first two coordinates of p − kFigureCenter in
// the view basis of gluLookAt(kFigureEye, origin, +y) (orthographic), p is drawn at pixel
// ((k + ½)·W/3 + s·u, H/2 + s·v), y from the bottom, with s = min(W/3, H) / kFigureSpan.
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

// The figure for a solved homework (row 0 at the top, as a PNG). Throws cglab::Error for a size
// below kFigureMinWidth × kFigureMinHeight.
Image draw_figure(const Solution& solution, int width = kFigureWidth, int height = kFigureHeight);

}  // namespace cglab::homework
