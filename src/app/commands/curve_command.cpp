// `cglab curve sample FILE --steps K [--method direct|forward]` (docs/reference.md, "Curves"): samples
// every segment of the closed Bézier curve through a value-set file at t = j/K, j = 0 … K, and
// prints CSV `segment,t,v0,v1,…` with %.17g numbers.
#include <cstdio>
#include <string>

#include "app/args.h"
#include "core/progress.h"
#include "core/standard_output.h"
#include "curves/bezier_curve.h"
#include "curves/curve_file.h"
#include "curves/forward_differences.h"

namespace cglab {

namespace {

void append_row(std::string& out, std::size_t segment, double t, std::span<const double> values) {
  char buffer[40];
  out += std::to_string(segment);
  std::snprintf(buffer, sizeof buffer, ",%.17g", t);
  out += buffer;
  for (double v : values) {
    std::snprintf(buffer, sizeof buffer, ",%.17g", v);
    out += buffer;
  }
  out += '\n';
}

}  // namespace

int run_curve_command(std::span<const std::string> args) {
  ArgParser parser("curve", "curve sample FILE --steps K [--method direct|forward]",
                   "Sample the closed piecewise Bezier curve through the value sets of FILE (one set a line,\n"
                   "n >= 3) at t = j/K, j = 0..K, on every segment; prints CSV segment,t,v0,v1,...\n"
                   "forward (default): forward differences restarted at every segment; direct: T*M_B*G_B.");
  parser.positional("ACTION", "sample")
      .positional("FILE", "the curve file (- for standard input)")
      .option("--steps", "K", "steps per segment (1 to 10000000)")
      .option("--method", "direct|forward", "evaluation method (default forward)");
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("ACTION") != "sample")
    parser.fail("unknown action '" + *parser.positional_value("ACTION") + "' (expected: sample)");
  if (!parser.has("--steps")) parser.fail("missing --steps K");
  const int steps = parser.get_int("--steps", 0, 1, 10000000);
  const std::string method = parser.get("--method", "forward");
  if (method != "direct" && method != "forward")
    parser.fail("--method must be direct or forward, not " + quote_token(method));
  const auto file = *parser.positional_value("FILE");

  const curves::BezierCurve curve(curves::read_curve_file(file, InputFile::Stdin::allowed));
  std::string out = "segment,t";
  for (std::size_t k = 0; k < curve.dimension(); ++k) out += ",v" + std::to_string(k);
  out += '\n';
  std::vector<double> value(curve.dimension());
  curves::ForwardDifferences differences;
  // Streamed: at most kChunk bytes of CSV are held, whatever K is (10^7 steps of one segment are
  // gigabytes of text).
  constexpr std::size_t kChunk = std::size_t(1) << 22;
  const std::uint64_t rows =
      static_cast<std::uint64_t>(curve.segment_count()) * (static_cast<std::uint64_t>(steps) + 1);
  Progress progress("curve sample", "samples", rows);
  std::uint64_t written = 0;
  for (std::size_t s = 0; s < curve.segment_count(); ++s) {
    if (method == "forward") differences.start(curve.coefficients(s), steps);
    for (int j = 0; j <= steps; ++j) {
      const double t = static_cast<double>(j) / steps;
      if (method == "forward") {
        append_row(out, s, t, differences.value());
        if (j < steps) differences.advance();
      } else {
        curve.evaluate(s, t, value);
        append_row(out, s, t, value);
      }
      if (out.size() > kChunk) {
        write_standard_output(out);  // stops at the first failed write, not after all of them
        out.clear();
        progress.update(written + static_cast<std::uint64_t>(j));
      }
    }
    written += static_cast<std::uint64_t>(steps) + 1;
  }
  write_standard_output(out);
  return 0;
}

}  // namespace cglab
