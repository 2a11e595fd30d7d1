// The fonts every panel, overlay and help page is drawn in: DejaVu Sans (regular and bold) and
// DejaVu Sans Mono from Debian's fonts-dejavu-core, embedded in the binary (the page and a copied
// binary have them too), with the glyphs the labs print — Latin-1, Greek, arrows, math operators,
// ⌈ ⌉ ⌊ ⌋, super- and subscripts — instead of Dear ImGui's ASCII-only built-in font.
#pragma once

struct ImFont;

namespace cglab {

struct UiFonts {
  ImFont* regular = nullptr;  // the default font of the context
  ImFont* bold = nullptr;
  ImFont* mono = nullptr;
  ImFont* heading = nullptr;  // bold, larger: headings of the about pages
};

// The text size in pixels at content scale 1.
constexpr float kUiFontSize = 15.0f;

// Adds the fonts, at kUiFontSize × content_scale, to the current ImGui context's atlas (replacing
// what it held) and makes the regular one the default; the style's sizes (padding, spacing,
// scrollbars) are scaled alike, its colours kept. The renderer backend uploads the atlas when it
// has no font texture: call before a context's first frame, and after a rebuild destroy the
// backend's font texture.
void install_ui_fonts(float content_scale = 1.0f);
// install_ui_fonts(content_scale) when the atlas does not hold the fonts at that scale yet (the
// first frame, a window moved to a monitor of another content scale); returns whether it rebuilt.
bool update_ui_fonts(float content_scale);
// The current context's fonts; each is the context's default font when install_ui_fonts was not
// called for it.
UiFonts ui_fonts();

}  // namespace cglab
