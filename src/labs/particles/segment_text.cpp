// See segment_text.h.
#include "labs/particles/segment_text.h"

#include "gl/gl.h"

namespace cglab {

namespace {

// Segments a–g as bits 0–6: a top, b upper right, c lower right, d bottom, e lower left,
// f upper left, g middle.
constexpr unsigned char kDigits[10] = {0x3F, 0x06, 0x5B, 0x4F, 0x66, 0x6D, 0x7D, 0x07, 0x7F, 0x6F};

void segment(double x0, double y0, double x1, double y1) {
  glVertex2d(x0, y0);
  glVertex2d(x1, y1);
}

}  // namespace

void draw_segment_text(std::string_view text, double x, double y, double h, bool align_right) {
  const double w = h * 0.55, advance = h * 0.8, dot_advance = h * 0.4;
  double width = 0;
  for (char ch : text) width += ch == '.' ? dot_advance : advance;
  if (align_right) x -= width;
  glBegin(GL_LINES);
  for (char ch : text) {
    if (ch == '.') {
      segment(x + 0.1 * h, y, x + 0.2 * h, y);
      x += dot_advance;
      continue;
    }
    if (ch == '-') segment(x, y + h / 2, x + w, y + h / 2);
    if (ch >= '0' && ch <= '9') {
      const unsigned bits = kDigits[ch - '0'];
      const double m = y + h / 2, t = y + h;
      if (bits & 0x01) segment(x, t, x + w, t);
      if (bits & 0x02) segment(x + w, t, x + w, m);
      if (bits & 0x04) segment(x + w, m, x + w, y);
      if (bits & 0x08) segment(x, y, x + w, y);
      if (bits & 0x10) segment(x, m, x, y);
      if (bits & 0x20) segment(x, t, x, m);
      if (bits & 0x40) segment(x, m, x + w, m);
    }
    x += advance;
  }
  glEnd();
}

}  // namespace cglab
