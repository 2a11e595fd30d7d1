// parse_markdown: md4c's callbacks (enter/leave block and span, text) folded into blocks of spans.
#include "labs/markdown_document.h"

#include <md4c.h>

namespace cglab {
namespace {

struct ListLevel {
  bool ordered = false;
  int next_number = 1;
};

struct Builder {
  std::vector<MarkdownBlock> blocks;
  std::vector<ListLevel> lists;
  MarkdownBlock* open = nullptr;  // the block text goes into, if any
  int bold = 0, italic = 0, code = 0;
  int quote = 0;

  void start(MarkdownBlock::Kind kind, int level = 0, int number = 0) {
    blocks.push_back({kind, level, number, {}});
    open = &blocks.back();
  }
  void add_text(std::string_view text, bool forced_code = false) {
    if (!open) start(MarkdownBlock::Kind::paragraph);  // text straight inside a list item
    MarkdownSpan style{"", bold > 0, italic > 0, code > 0 || forced_code};
    auto& spans = open->spans;
    if (!spans.empty() && spans.back().bold == style.bold && spans.back().italic == style.italic &&
        spans.back().code == style.code) {
      spans.back().text.append(text);
      return;
    }
    style.text = text;
    spans.push_back(std::move(style));
  }
};

int enter_block(MD_BLOCKTYPE type, void* detail, void* data) {
  auto& b = *static_cast<Builder*>(data);
  switch (type) {
    case MD_BLOCK_H:
      b.start(MarkdownBlock::Kind::heading, static_cast<int>(static_cast<MD_BLOCK_H_DETAIL*>(detail)->level));
      break;
    case MD_BLOCK_P:
      // A list item's first paragraph is the item itself; later ones are paragraphs of their own.
      if (!b.open || !b.open->spans.empty()) b.start(MarkdownBlock::Kind::paragraph);
      break;
    case MD_BLOCK_UL:
      b.lists.push_back({false, 0});
      break;
    case MD_BLOCK_OL:
      b.lists.push_back({true, static_cast<int>(static_cast<MD_BLOCK_OL_DETAIL*>(detail)->start)});
      break;
    case MD_BLOCK_LI: {
      ListLevel& list = b.lists.empty() ? b.lists.emplace_back() : b.lists.back();
      b.start(MarkdownBlock::Kind::list_item, static_cast<int>(b.lists.size()), list.ordered ? list.next_number++ : 0);
      break;
    }
    case MD_BLOCK_CODE:
      b.start(MarkdownBlock::Kind::code_block);
      break;
    case MD_BLOCK_HR:
      b.start(MarkdownBlock::Kind::rule);
      b.open = nullptr;
      break;
    case MD_BLOCK_QUOTE:
      ++b.quote;
      break;
    default:
      break;
  }
  return 0;
}

int leave_block(MD_BLOCKTYPE type, void*, void* data) {
  auto& b = *static_cast<Builder*>(data);
  switch (type) {
    case MD_BLOCK_UL:
    case MD_BLOCK_OL:
      if (!b.lists.empty()) b.lists.pop_back();
      b.open = nullptr;
      break;
    case MD_BLOCK_QUOTE:
      --b.quote;
      break;
    case MD_BLOCK_LI:
    case MD_BLOCK_H:
    case MD_BLOCK_P:
    case MD_BLOCK_CODE:
      b.open = nullptr;
      break;
    default:
      break;
  }
  return 0;
}

int enter_span(MD_SPANTYPE type, void*, void* data) {
  auto& b = *static_cast<Builder*>(data);
  if (type == MD_SPAN_STRONG) ++b.bold;
  if (type == MD_SPAN_EM) ++b.italic;
  if (type == MD_SPAN_CODE) ++b.code;
  return 0;
}

int leave_span(MD_SPANTYPE type, void*, void* data) {
  auto& b = *static_cast<Builder*>(data);
  if (type == MD_SPAN_STRONG) --b.bold;
  if (type == MD_SPAN_EM) --b.italic;
  if (type == MD_SPAN_CODE) --b.code;
  return 0;
}

int text(MD_TEXTTYPE type, const MD_CHAR* chars, MD_SIZE size, void* data) {
  auto& b = *static_cast<Builder*>(data);
  const bool in_code_block = b.open && b.open->kind == MarkdownBlock::Kind::code_block;
  switch (type) {
    case MD_TEXT_SOFTBR:
      b.add_text(" ");
      break;  // a line break inside a paragraph is a space
    case MD_TEXT_BR:
      b.add_text("\n");
      break;
    case MD_TEXT_NULLCHAR:
      b.add_text("\xEF\xBF\xBD");
      break;  // U+FFFD, as CommonMark says
    default:
      b.add_text(std::string_view(chars, size), in_code_block);
      break;
  }
  return 0;
}

}  // namespace

std::vector<MarkdownBlock> parse_markdown(std::string_view markdown) {
  Builder builder;
  MD_PARSER parser{};
  parser.abi_version = 0;
  parser.flags = MD_FLAG_NOHTML;
  parser.enter_block = enter_block;
  parser.leave_block = leave_block;
  parser.enter_span = enter_span;
  parser.leave_span = leave_span;
  parser.text = text;
  md_parse(markdown.data(), static_cast<MD_SIZE>(markdown.size()), &parser, &builder);
  // A code block's text ends with its last newline, which draws as an empty line.
  for (MarkdownBlock& block : builder.blocks)
    if (block.kind == MarkdownBlock::Kind::code_block && !block.spans.empty())
      while (!block.spans.back().text.empty() && block.spans.back().text.back() == '\n')
        block.spans.back().text.pop_back();
  return std::move(builder.blocks);
}

}  // namespace cglab
