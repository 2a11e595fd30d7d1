// Draws a parsed Markdown document (labs/markdown_document.h) with Dear ImGui in the UI's fonts
// (labs/ui_fonts.h): headings in the large bold face, bold spans bold, code spans in the mono face
// on a tinted background, lists with bullets or numbers, code blocks as boxed mono text, every
// paragraph wrapped at `wrap_width` pixels across its mixed spans.
#pragma once

#include <vector>

#include "labs/markdown_document.h"

namespace cglab {

void draw_markdown(const std::vector<MarkdownBlock>& blocks, float wrap_width);

}  // namespace cglab
