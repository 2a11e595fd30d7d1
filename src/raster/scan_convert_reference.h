// Assignment 1's scan conversion written plainly, to be read first: the spec's algorithm to the
// letter, in doubles, one pixel at a time — sort the vertices by y; walk scan lines y0 … y1−1
// between L01 and L02 and y1 … y2 between L12 and L02; carry each edge's x and color up one line
// at a time by precomputed ratios (DDA); set pixels ⌈xL⌉ … ⌊xR⌋, the color starting at
// R_L + (⌈xL⌉ − xL)·ΔR and growing by ΔR = (R_R − R_L)/(xR − xL) per pixel.
//
// scan_convert.h is the same algorithm made fast (exact integer DDA, clipping, fixed-point spans)
// and is tested to set exactly the pixels this one sets, with colors within one level
// (tests/raster/scan_convert_reference_test.cpp).
#pragma once

#include "raster/frame_buffer.h"
#include "raster/scan_convert.h"

namespace cglab::raster {

// The reference visits every scan line from y0 to y2, and its doubles stay exact enough for
// ⌈xL⌉ and ⌊xR⌋ only for moderate coordinates: it refuses (cglab::Error) vertices beyond this.
constexpr int kReferenceMaxCoordinate = 10'000;

// Draws the triangle as scan_convert_triangle does (colors 0 … 255; pixels outside the frame
// buffer are skipped).
void scan_convert_triangle_reference(FrameBuffer& frame, const Vertex& a, const Vertex& b, const Vertex& c);

}  // namespace cglab::raster
