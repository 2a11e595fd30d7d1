// Fuzz target for the line reader every input file goes through (core/text_input.h): line numbers,
// comments, tokens, and the strict number parsers, checked against the C library they refine.
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/text_input.h"
#include "fuzz_support.h"

using namespace cglab;

namespace {

void check_number_parsers(const std::string& token) {
  if (const auto value = parse_double(token)) {
    fuzz::require(std::isfinite(*value), "parse_double returned a non-finite value for '" + token + "'");
    char* end = nullptr;
    const double reference = std::strtod(token.c_str(), &end);
    fuzz::require(end == token.c_str() + token.size() && reference == *value,
                  "parse_double disagrees with strtod on '" + token + "'");
  }
  if (const auto value = parse_integer(token, -1000, 1000000)) {
    fuzz::require(*value >= -1000 && *value <= 1000000, "parse_integer out of its range on '" + token + "'");
    fuzz::require(std::strtoll(token.c_str(), nullptr, 10) == *value,
                  "parse_integer disagrees with strtoll on '" + token + "'");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the reader's mode: comments on/off, and the CSV separator.
  const bool comments = data[0] & 1;
  const char separator = (data[0] & 2) ? ',' : '\0';
  const std::string_view text = fuzz::as_text(data + 1, size - 1);
  long long physical_lines = 1;
  for (char c : text) physical_lines += c == '\n';
  fuzz::expect_success_or_refusal(text, "fuzz.txt", [&] {
    TextInput input = TextInput::from_string("fuzz.txt", std::string(text), comments ? '#' : '\0');
    int previous = 0;
    bool refused_once = false;
    while (const auto line = input.next(separator)) {
      fuzz::require(line->number > previous && line->number <= physical_lines,
                    "line numbers not increasing within the file");
      previous = line->number;
      fuzz::require(!line->tokens.empty(), "a line without tokens was returned");
      for (const std::string_view view : line->tokens) {
        const std::string token(view);
        fuzz::require(token.find('\n') == std::string::npos, "token holds a line break");
        if (separator == '\0') {
          fuzz::require(!token.empty() && token.find_first_of(" \t\r\f\v") == std::string::npos,
                        "token holds whitespace");
        } else {  // separated fields may be empty or hold inner spaces, but are trimmed
          const char* space = " \t\r\f\v";
          fuzz::require(token.empty() || (!std::strchr(space, token.front()) && !std::strchr(space, token.back())),
                        "field not trimmed");
        }
        fuzz::require(!comments || token.find('#') == std::string::npos, "token holds a comment");
        fuzz::require(separator == '\0' || token.find(separator) == std::string::npos, "token holds the separator");
        check_number_parsers(token);
      }
      // A refusal by the reporting helper names this line (checked once per input: exceptions
      // are slow under ASan, and every line but the first refused one is the same test).
      if (!refused_once && !parse_double(line->tokens[0])) {
        refused_once = true;
        try {
          input.number(*line, 0, "a number");
          fuzz::violated("TextInput::number accepted what parse_double refused");
        } catch (const InputError& e) {
          fuzz::require(e.line() == line->number, "TextInput::number reported another line");
        }
      }
    }
  });
  return 0;
}
