// See curve_file.h.
#include "curves/curve_file.h"

#include <cmath>

#include "core/controls.h"
#include "core/text_input.h"

namespace cglab::curves {

namespace {

ValueSets read_sets(TextInput& in) {
  ValueSets sets;
  int first_line = 0;
  int last_line = 0;
  while (auto line = in.next()) {
    last_line = line->number;
    if (!sets.empty() && line->tokens.size() != sets.front().size())
      in.fail(line->number, "expected " + std::to_string(sets.front().size()) + " numbers (as on line " +
                                std::to_string(first_line) + "), found " + std::to_string(line->tokens.size()));
    if (sets.empty()) first_line = line->number;
    std::vector<double> values(line->tokens.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      values[i] = in.number(*line, i, "a value");
      if (!(std::abs(values[i]) <= kMaxCurveValue))
        in.fail(line->number, "value " + std::string(line->tokens[i]) + " is too large for a curve (at most 1e300" +
                                  " in magnitude, so that its cubic coefficients and samples stay finite)");
    }
    sets.push_back(std::move(values));
  }
  if (sets.size() < 3)
    in.fail(last_line == 0 ? 1 : last_line,
            "a curve needs at least 3 sets of values (one a line), found " + std::to_string(sets.size()));
  return sets;
}

// One set a line; 4096 values a set is far beyond any curve's dimension.
TextLimits curve_limits(InputFile::Stdin stdin_mode = InputFile::Stdin::refused) {
  return {.max_bytes = std::size_t(64) << 20,
          .max_line_bytes = std::size_t(1) << 20,
          .max_tokens = 4096,
          .stdin_mode = stdin_mode};
}

}  // namespace

ValueSets read_curve_file(const std::string& path, InputFile::Stdin stdin_mode) {
  TextInput in = TextInput::open(path, curve_limits(stdin_mode));
  return read_sets(in);
}

ValueSets parse_curve_text(const std::string& name, const std::string& text) {
  TextInput in = TextInput::from_string(name, text, curve_limits());
  return read_sets(in);
}

std::string format_curve_text(const ValueSets& sets, const std::string& header_comment) {
  std::string out;
  if (!header_comment.empty()) out += "# " + header_comment + "\n";
  for (const auto& set : sets) {
    for (std::size_t i = 0; i < set.size(); ++i) out += (i ? " " : "") + format_number(set[i]);
    out += "\n";
  }
  return out;
}

}  // namespace cglab::curves
