// The about pages as formatted text: parse_markdown's blocks for each Markdown construct the
// labs' about.md files use (checked against the CommonMark reading written out here), no raw
// Markdown syntax left in any shipped about page's text, and a glyph in the UI fonts for every
// character those pages hold (Dear ImGui's built-in font had none for ≤ − ⌈ ⌉ Δ θ).
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "labs/markdown_document.h"
#include "labs/markdown_view.h"
#include "labs/ui_fonts.h"

namespace cglab {
namespace {

using Kind = MarkdownBlock::Kind;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string all_text(const MarkdownBlock& block) {
  std::string text;
  for (const MarkdownSpan& span : block.spans) text += span.text;
  return text;
}

TEST(Markdown, HeadingsParagraphsAndSpans) {
  const auto blocks = parse_markdown("# Raster\n\nPixels **⌈xL⌉** to `⌊xR⌋`,\n*then* done.\n\n### Small\n");
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].kind, Kind::heading);
  EXPECT_EQ(blocks[0].level, 1);
  EXPECT_EQ(all_text(blocks[0]), "Raster");
  EXPECT_EQ(blocks[1].kind, Kind::paragraph);
  const std::vector<MarkdownSpan> expected = {{"Pixels ", false, false, false}, {"⌈xL⌉", true, false, false},
                                              {" to ", false, false, false},    {"⌊xR⌋", false, false, true},
                                              {", ", false, false, false},      {"then", false, true, false},
                                              {" done.", false, false, false}};
  EXPECT_EQ(blocks[1].spans, expected);  // the soft line break became a space
  EXPECT_EQ(blocks[2].level, 3);
}

TEST(Markdown, ListsNestAndNumber) {
  const auto blocks = parse_markdown("- one\n- two\n  - inner\n\n3. third\n4. fourth\n");
  ASSERT_EQ(blocks.size(), 5u);
  for (const auto& block : blocks) EXPECT_EQ(block.kind, Kind::list_item);
  EXPECT_EQ(all_text(blocks[0]), "one");
  EXPECT_EQ(blocks[0].level, 1);
  EXPECT_EQ(blocks[0].number, 0);
  EXPECT_EQ(all_text(blocks[2]), "inner");
  EXPECT_EQ(blocks[2].level, 2);
  EXPECT_EQ(blocks[3].number, 3);
  EXPECT_EQ(blocks[4].number, 4);
  EXPECT_EQ(blocks[4].level, 1);
}

TEST(Markdown, CodeBlocksKeepTheirLines) {
  const auto blocks = parse_markdown("Before:\n\n```\nglPushMatrix();\n  glRotatef(a, 0, 1, 0);\n```\n");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[1].kind, Kind::code_block);
  ASSERT_EQ(blocks[1].spans.size(), 1u);
  EXPECT_TRUE(blocks[1].spans[0].code);
  EXPECT_EQ(blocks[1].spans[0].text, "glPushMatrix();\n  glRotatef(a, 0, 1, 0);");
}

// The shipped about pages: every one parses into text with no Markdown syntax left over.
std::vector<std::filesystem::path> about_pages() {
  std::vector<std::filesystem::path> pages;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(CGLAB_SOURCE_DIR) + "/src/labs"))
    if (std::filesystem::exists(entry.path() / "about.md")) pages.push_back(entry.path() / "about.md");
  return pages;
}

TEST(Markdown, NoShippedAboutPageLeavesRawSyntax) {
  const auto pages = about_pages();
  ASSERT_GE(pages.size(), 6u);
  for (const auto& page : pages) {
    SCOPED_TRACE(page.string());
    const auto blocks = parse_markdown(read_file(page));
    ASSERT_GT(blocks.size(), 5u);
    EXPECT_EQ(blocks[0].kind, Kind::heading);
    for (const auto& block : blocks) {
      if (block.kind == Kind::code_block) continue;
      for (const auto& span : block.spans) {
        if (span.code) continue;
        EXPECT_EQ(span.text.find("**"), std::string::npos) << span.text;
        EXPECT_EQ(span.text.find('`'), std::string::npos) << span.text;
        EXPECT_NE(span.text.rfind("## ", 0), 0u) << span.text;
      }
    }
  }
}

// The code points of a UTF-8 text.
std::vector<unsigned> code_points(const std::string& text) {
  std::vector<unsigned> points;
  for (std::size_t i = 0; i < text.size();) {
    unsigned c = static_cast<unsigned char>(text[i]);
    int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
    unsigned point = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra && i + k < text.size(); ++k) point = (point << 6) | (text[i + k] & 0x3F);
    points.push_back(point);
    i += 1 + extra;
  }
  return points;
}

class UiFontsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the test's folder
    install_ui_fonts(1.0f);
    unsigned char* pixels;
    int width, height;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);  // builds the atlas, on the CPU
  }
  void TearDown() override { ImGui::DestroyContext(); }
};

TEST_F(UiFontsTest, EveryCharacterOfTheAboutPagesHasAGlyph) {
  const UiFonts fonts = ui_fonts();
  ASSERT_NE(fonts.regular, fonts.bold);
  ASSERT_NE(fonts.regular, fonts.mono);
  for (const auto& page : about_pages())
    for (unsigned point : code_points(read_file(page))) {
      if (point < 0x20) continue;
      for (ImFont* font : {fonts.regular, fonts.bold, fonts.mono})
        EXPECT_NE(font->FindGlyphNoFallback(static_cast<ImWchar>(point)), nullptr)
            << page.filename() << ": U+" << std::hex << point;
    }
}

// One character of each range the labs print is a glyph of its own in every face, not the
// fallback '?' Dear ImGui's built-in font drew for them.
TEST_F(UiFontsTest, EachGlyphRangeTheLabsPrintIsInTheAtlas) {
  const unsigned samples[] = {0x00E9 /* é */, 0x00D7 /* × */, 0x0302 /* combining ^ */, 0x03B8 /* θ */, 0x0394 /* Δ */,
                              0x2014 /* — */, 0x207B /* ⁻ */, 0x2192 /* → */,           0x2212 /* − */, 0x2264 /* ≤ */,
                              0x2308 /* ⌈ */, 0x2309 /* ⌉ */, 0x230A /* ⌊ */,           0x25A0 /* ■ */};
  const UiFonts fonts = ui_fonts();
  for (ImFont* font : {fonts.regular, fonts.bold, fonts.mono, fonts.heading})
    for (const unsigned point : samples) {
      const ImFontGlyph* glyph = font->FindGlyphNoFallback(static_cast<ImWchar>(point));
      ASSERT_NE(glyph, nullptr) << "U+" << std::hex << point;
      EXPECT_NE(glyph, font->FindGlyphNoFallback('?')) << "U+" << std::hex << point;
      if (point < 0x0300 || point > 0x036F) {  // marks combine: no advance of their own
        EXPECT_GT(glyph->AdvanceX, 0) << "U+" << std::hex << point;
      }
    }
}

TEST_F(UiFontsTest, TheFontsScaleWithTheContent) {
  EXPECT_FLOAT_EQ(ui_fonts().regular->FontSize, kUiFontSize);
  EXPECT_FLOAT_EQ(ui_fonts().heading->FontSize, kUiFontSize * 1.3f);
  ImGui::DestroyContext();
  ImGui::CreateContext();
  install_ui_fonts(2.0f);
  unsigned char* pixels;
  int width, height;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  EXPECT_FLOAT_EQ(ui_fonts().regular->FontSize, 2 * kUiFontSize);
  // A monitor of another scale rebuilds the atlas once, and the style's sizes are scaled from
  // ImGui's defaults, not again on top of the last scale.
  EXPECT_FALSE(update_ui_fonts(2.0f));
  EXPECT_TRUE(update_ui_fonts(1.5f));
  EXPECT_FALSE(update_ui_fonts(1.5f));  // once, even before the atlas is built again
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  EXPECT_FLOAT_EQ(ui_fonts().regular->FontSize, 1.5f * kUiFontSize);
  EXPECT_FLOAT_EQ(ImGui::GetStyle().WindowPadding.x, ImGuiStyle().WindowPadding.x * 1.5f);
}

// A long paragraph wraps inside the width it is given, in a frame drawn without a renderer.
TEST_F(UiFontsTest, ParagraphsWrapWithinTheirWidth) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(800, 600);
  io.DeltaTime = 1.0f / 60;
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(800, 600));
  ImGui::Begin("about");
  const float start_y = ImGui::GetCursorPosY();
  std::string long_text;
  for (int i = 0; i < 40; ++i) long_text += "word **bold** `code` ";
  draw_markdown(parse_markdown(long_text), 200.0f);
  const float height = ImGui::GetCursorPosY() - start_y;
  ImGui::End();
  ImGui::EndFrame();
  // 120 words of ~40 px each in 200 px: many lines, not one.
  EXPECT_GT(height, 10 * ImGui::GetTextLineHeight());
}

}  // namespace
}  // namespace cglab
