// Line reading and strict numbers: comments, physical line numbers, refusals.
#include "core/text_input.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace cglab {
namespace {

TEST(ParseDouble, AcceptsWhatStrtodReads) {
  EXPECT_EQ(parse_double("1"), 1.0);
  EXPECT_EQ(parse_double("-2.5e3"), -2500.0);
  EXPECT_EQ(parse_double(".5"), 0.5);
  EXPECT_EQ(parse_double("+7."), 7.0);
  EXPECT_EQ(parse_double("1e-400"), 0.0);  // underflow to zero is a finite number
}

TEST(ParseDouble, RefusesNonFiniteAndJunk) {
  for (const char* bad : {"nan", "NaN", "inf", "-Infinity", "1e999", "-1e400", "", "1.0x", "1,0", "0x", "--1", " "})
    EXPECT_FALSE(parse_double(bad).has_value()) << bad;
}

TEST(ParseInteger, RangeAndSyntax) {
  EXPECT_EQ(parse_integer("42", 0, 100), 42);
  EXPECT_EQ(parse_integer("-3", -5, 5), -3);
  EXPECT_FALSE(parse_integer("101", 0, 100));
  EXPECT_FALSE(parse_integer("4.0", 0, 100));
  EXPECT_FALSE(parse_integer("99999999999999999999999", 0, 100));
  EXPECT_FALSE(parse_integer("", 0, 100));
}

TEST(TextInput, SkipsCommentsAndBlanksKeepingPhysicalLineNumbers) {
  auto in = TextInput::from_string("t.txt", "# header\n\nsphere 1 2 # trailing\r\n   \n\tlight 3\n");
  auto a = in.next();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->number, 3);
  EXPECT_EQ(a->tokens, (std::vector<std::string_view>{"sphere", "1", "2"}));
  auto b = in.next();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->number, 5);
  EXPECT_EQ(b->tokens.size(), 2u);
  EXPECT_FALSE(in.next());
}

TEST(TextInput, ErrorsNameFileAndLine) {
  auto in = TextInput::from_string("scene.txt", "\n\nsphere 1 nan\n");
  auto line = in.next();
  ASSERT_TRUE(line);
  try {
    in.number(*line, 2, "the radius");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scene.txt");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("scene.txt:3: expected the radius"), std::string::npos) << e.what();
  }
  EXPECT_THROW(in.number(*line, 9, "x"), InputError);
  EXPECT_THROW(in.integer(*line, 1, "count", 5, 10), InputError);
}

TEST(TextInput, CsvSeparatorAndNulBytes) {
  auto csv = TextInput::from_string("s.csv", "id,px\n1,2.5\n", '\0');
  auto header = csv.next(',');
  ASSERT_TRUE(header);
  EXPECT_EQ(header->tokens, (std::vector<std::string_view>{"id", "px"}));
  auto binary = TextInput::from_string("b.bin", std::string("ok\nbad\0line\n", 12));
  EXPECT_TRUE(binary.next());
  EXPECT_THROW(binary.next(), InputError);
}

TEST(SplitTokens, SeparatedFieldsKeepEmptiesAndTrim) {
  using V = std::vector<std::string_view>;
  EXPECT_EQ(split_tokens("1,,2", ','), (V{"1", "", "2"}));
  EXPECT_EQ(split_tokens(" 1 , 2 ,3 ", ','), (V{"1", "2", "3"}));
  EXPECT_EQ(split_tokens("1,2,", ','), (V{"1", "2", ""}));
  EXPECT_EQ(split_tokens("1 2,3", ','), (V{"1 2", "3"}));  // a space is not a separator here
  EXPECT_TRUE(split_tokens("  \t ", ',').empty());
  EXPECT_EQ(split_tokens("  a\tb  c ", 0), (V{"a", "b", "c"}));
}

TEST(TextInput, MissingFileIsAnInputError) { EXPECT_THROW(TextInput::open("/nonexistent/dir/file.txt"), InputError); }

TEST(TextInput, StreamsLinesAcrossReadChunksWithTheirNumbers) {
  // 200000 lines (about 2.6 MB: many 64 kB reads, lines split across them), checked against the
  // numbers that were written.
  const std::string path =
      (std::filesystem::temp_directory_path() / ("cglab-stream-" + std::to_string(getpid()) + ".txt")).string();
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 1; i <= 200000; ++i) out << i << " " << 2 * i << (i % 7 == 0 ? "  # note\r\n" : "\n");
  }
  TextInput in = TextInput::open(path);
  int expected = 0;
  while (const auto line = in.next()) {
    ++expected;
    ASSERT_EQ(line->number, expected);
    ASSERT_EQ(line->tokens.size(), 2u);
    ASSERT_EQ(in.integer(*line, 0, "i", 0, 1 << 30), expected);
    ASSERT_EQ(in.integer(*line, 1, "2i", 0, 1 << 30), 2 * expected);
  }
  EXPECT_EQ(expected, 200000);
  std::filesystem::remove(path);
}

TEST(TextInput, LineAndTokenLimitsNameTheLine) {
  TextLimits limits;
  limits.max_line_bytes = 100;
  limits.max_tokens = 4;
  auto long_line = TextInput::from_string("l.txt", "ok\n" + std::string(101, 'x') + "\n", limits);
  EXPECT_TRUE(long_line.next());
  try {
    long_line.next();
    FAIL() << "a 101-byte line passed a 100-byte limit";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "l.txt:2: line is longer than 100 bytes (the limit for this kind of file)");
  }
  auto many = TextInput::from_string("t.txt", "1 2 3 4\n1 2 3 4 5\n", limits);
  EXPECT_EQ(many.next()->tokens.size(), 4u);
  EXPECT_THROW(many.next(), InputError);
}

TEST(TextInput, ByteOrderMarkIsSkippedOnlyAtTheStart) {
  auto in = TextInput::from_string("b.txt", "\xEF\xBB\xBFsphere 1\n\xEF\xBB\xBFx\n");
  EXPECT_EQ(in.next()->tokens[0], "sphere");
  EXPECT_EQ(in.next()->tokens[0], "\xEF\xBB\xBFx");  // later ones are data (and echoed escaped)
}

TEST(InputError, LineZeroIsTheWholeFileAndEchoesAreEscaped) {
  EXPECT_EQ(std::string(InputError("f.scene", 0, "cannot open: No such file or directory").what()),
            "f.scene: cannot open: No such file or directory");
  EXPECT_EQ(std::string(InputError("f.scene", 3, "found 'a\x1b[0m\x7f\xff\xc3\xa9'").what()),
            "f.scene:3: found 'a\\x1B[0m\\x7F\\xFF\xc3\xa9'");
  EXPECT_EQ(escape_for_message("\xe2\x82\xac ok\t\xc0\xaf"),
            "\xe2\x82\xac ok\\x09\\xC0\\xAF");  // euro sign kept; tab, overlong '/' escaped
  EXPECT_EQ(escape_for_message(escape_for_message("\x01\xed\xa0\x80")),
            "\\x01\\xED\\xA0\\x80");  // idempotent; a surrogate is not UTF-8
  EXPECT_EQ(quote_token(std::string(100, 'z')), "'" + std::string(40, 'z') + "\u2026' (100 bytes)");
}

}  // namespace
}  // namespace cglab
