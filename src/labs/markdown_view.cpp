// draw_markdown: ImGui wraps one run of text in one font, so a paragraph of mixed spans is laid
// out here word by word — each word measured in its own font and moved to a new line when it would
// cross the wrap width.
#include "labs/markdown_view.h"

#include <imgui.h>

#include <string>
#include <string_view>

#include "labs/ui_fonts.h"

namespace cglab {
namespace {

ImFont* font_of(const MarkdownSpan& span, const UiFonts& fonts) {
  if (span.code) return fonts.mono;
  return span.bold ? fonts.bold : fonts.regular;
}

// The pieces a span breaks into: each word together with the spaces before it.
std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> pieces;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find_first_not_of(' ', start);
    if (end == std::string_view::npos) end = text.size();
    end = text.find_first_of(" \n", end);
    if (end == std::string_view::npos) end = text.size();
    pieces.push_back(text.substr(start, end - start));
    start = end;
    if (start < text.size() && text[start] == '\n') {  // a hard break is a piece of its own
      pieces.push_back(text.substr(start, 1));
      ++start;
    }
  }
  return pieces;
}

void draw_spans(const std::vector<MarkdownSpan>& spans, ImFont* base, float wrap_width) {
  const UiFonts fonts = ui_fonts();
  const float line_start = ImGui::GetCursorPosX();
  const float right = line_start + wrap_width;
  bool first = true;
  for (const MarkdownSpan& span : spans) {
    ImFont* font = span.bold || span.code ? font_of(span, fonts) : base;
    ImGui::PushFont(font);
    for (std::string_view piece : words(span.text)) {
      if (piece == "\n") {
        ImGui::NewLine();
        ImGui::SetCursorPosX(line_start);
        first = true;
        continue;
      }
      if (!first) {
        ImGui::SameLine(0, 0);
        const float width = ImGui::CalcTextSize(piece.data(), piece.data() + piece.size()).x;
        if (ImGui::GetCursorPosX() + width > right) {
          ImGui::NewLine();
          ImGui::SetCursorPosX(line_start);
          piece.remove_prefix(std::min(piece.find_first_not_of(' '), piece.size()));  // no space opens a line
        }
      }
      if (span.code) {
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const ImVec2 size = ImGui::CalcTextSize(piece.data(), piece.data() + piece.size());
        ImGui::GetWindowDrawList()->AddRectFilled(at, ImVec2(at.x + size.x, at.y + size.y),
                                                  ImGui::GetColorU32(ImGuiCol_FrameBg));
      }
      ImGui::TextUnformatted(piece.data(), piece.data() + piece.size());
      first = false;
    }
    ImGui::PopFont();
  }
  if (first) ImGui::NewLine();  // an empty block still takes its line
}

}  // namespace

void draw_markdown(const std::vector<MarkdownBlock>& blocks, float wrap_width) {
  const UiFonts fonts = ui_fonts();
  const float em = ImGui::GetFontSize();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const MarkdownBlock& block = blocks[i];
    switch (block.kind) {
      case MarkdownBlock::Kind::heading:
        if (i > 0) ImGui::Spacing();
        draw_spans(block.spans, block.level <= 2 ? fonts.heading : fonts.bold, wrap_width);
        if (block.level <= 2) ImGui::Separator();
        break;
      case MarkdownBlock::Kind::paragraph:
        draw_spans(block.spans, fonts.regular, wrap_width);
        break;
      case MarkdownBlock::Kind::list_item: {
        const float indent = em * static_cast<float>(block.level);
        ImGui::Indent(indent);
        const std::string marker = block.number > 0 ? std::to_string(block.number) + "." : "\xE2\x80\xA2";  // •
        ImGui::TextUnformatted(marker.c_str());
        // The item's lines, wrapped ones too, start one marker's width right of it.
        ImGui::SameLine(0, std::max(em * 0.4f, em * 1.1f - ImGui::CalcTextSize(marker.c_str()).x));
        draw_spans(block.spans, fonts.regular, wrap_width - indent);
        ImGui::Unindent(indent);
        break;
      }
      case MarkdownBlock::Kind::code_block: {
        ImGui::PushFont(fonts.mono);
        const std::string& text = block.spans.empty() ? std::string() : block.spans.front().text;
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const ImVec2 size = ImGui::CalcTextSize(text.c_str());
        const float pad = em * 0.3f;
        ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(at.x, at.y),
                                                  ImVec2(at.x + size.x + 2 * pad, at.y + size.y + 2 * pad),
                                                  ImGui::GetColorU32(ImGuiCol_FrameBg));
        ImGui::SetCursorScreenPos(ImVec2(at.x + pad, at.y + pad));
        ImGui::TextUnformatted(text.c_str());
        ImGui::Dummy(ImVec2(0, pad));
        ImGui::PopFont();
        break;
      }
      case MarkdownBlock::Kind::rule:
        ImGui::Separator();
        break;
    }
  }
}

}  // namespace cglab
