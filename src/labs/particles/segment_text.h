// Numbers for the color legend drawn with GL lines as seven-segment digits, so the legend is
// readable in `cglab shot` images too (no font or ImGui there). Digits, '.', '-' and spaces.
#pragma once

#include <string_view>

namespace cglab {

// Draws `text` with its lower-left corner at (x, y) in the current (pixel) coordinates, digits of
// height h; with align_right, (x, y) is the lower-right corner instead.
void draw_segment_text(std::string_view text, double x, double y, double h, bool align_right = false);

}  // namespace cglab
