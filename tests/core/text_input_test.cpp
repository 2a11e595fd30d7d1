// Line reading and strict numbers: comments, physical line numbers, refusals.
#include "core/text_input.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(a->tokens, (std::vector<std::string>{"sphere", "1", "2"}));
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
  EXPECT_EQ(header->tokens, (std::vector<std::string>{"id", "px"}));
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

TEST(TextInput, MissingFileIsAnInputError) {
  EXPECT_THROW(TextInput::open("/nonexistent/dir/file.txt"), InputError);
}

}  // namespace
}  // namespace cglab
