// Reading a curve file (Assignment 5 Part II, "Read input from an ASCII file giving the n sets of
// values, one per line"; docs/reference.md, "Curves"): n >= 3 lines, each the same count of
// whitespace-separated numbers. `#` comments and blank lines are skipped; errors are FILE:LINE.
#pragma once

#include <string>
#include <vector>

#include "core/input_file.h"

namespace cglab::curves {

// The n sets of values p_0 … p_(n-1), each of the same dimension (at least 1).
using ValueSets = std::vector<std::vector<double>>;

// The largest magnitude a curve value may have (docs/hardening.md): a
// segment's cubic coefficients are sums of up to 8 control values and forward differences add a
// few more, so 1e300 leaves every intermediate finite; 1e308 would sample as nan.
inline constexpr double kMaxCurveValue = 1e300;

// With InputFile::Stdin::allowed (the command line's choice, never a lab's or a replay's), "-"
// is standard input.
ValueSets read_curve_file(const std::string& path, InputFile::Stdin stdin_mode = InputFile::Stdin::refused);
// The same, from text in memory (the lab's editor and the tests); `name` appears in errors.
ValueSets parse_curve_text(const std::string& name, const std::string& text);
// The file format back: one set a line, numbers as %.17g, so reading it gives the same values.
std::string format_curve_text(const ValueSets& sets, const std::string& header_comment);

}  // namespace cglab::curves
