// A lab's "About this assignment" text (labs/LAB/about.md) as formatted blocks: headings,
// paragraphs, list items and code, each a run of plain, bold, italic and code spans. Parsed by
// md4c (Debian's CommonMark parser), so the page shows what any Markdown reader would; drawn by
// labs/markdown_view.h. No ImGui or GL here, so the structure is tested alone.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cglab {

struct MarkdownSpan {
  std::string text;
  bool bold = false;
  bool italic = false;
  bool code = false;  // an inline `code span`
  bool operator==(const MarkdownSpan&) const = default;
};

struct MarkdownBlock {
  enum class Kind { heading, paragraph, list_item, code_block, rule };
  Kind kind = Kind::paragraph;
  int level = 0;                    // heading: 1-6; list_item: nesting depth from 1; else 0
  int number = 0;                   // list_item of an ordered list: its number; 0 for a bullet
  std::vector<MarkdownSpan> spans;  // code_block: one span holding its lines
};

std::vector<MarkdownBlock> parse_markdown(std::string_view text);

}  // namespace cglab
