// `cglab homework [--json | --questions | --figure OUT.png [--size WxH] [-q]]` (docs/reference.md,
// "Homework"): the written homework's worked answers, the contract's JSON object,
// the questions alone (for instructors), or the figure of the triangle, its normal and the T and R
// steps as a PNG. The solving, the wording and the drawing live in src/homework/.
#include <cstdio>

#include "app/args.h"
#include "core/error.h"
#include "core/image.h"
#include "core/output_file.h"
#include "core/standard_output.h"
#include "homework/homework.h"
#include "homework/homework_figure.h"
#include "homework/homework_questions.h"
#include "homework/homework_report.h"

namespace cglab {

int run_homework_command(std::span<const std::string> args) {
  ArgParser parser(
      "homework", "homework [--json | --questions | --figure OUT.png [--size WxH] [-q]]",
      "Solve the written homework (P0 = (8,3,3), P1 = (20,3,-3), P2 = (8,12,3)) with cglab's math library.\n"
      "--figure draws three panels, each the same view from the reader's side (x right, y up, z toward\n"
      "the reader; an eye marks the reader, beyond the +z axis): 1. the triangle and its normal n;\n"
      "2. the translation T: the triangle before (gray), the arrow -P1 from P1 to the origin (yellow),\n"
      "the translated triangle; 3. the rotation R: the translated triangle (gray), the turn about y\n"
      "laying P0' on the +z axis (cyan arc), the rotated triangle. The triangle of each step is orange,\n"
      "its normal a magenta arrow from its centroid (in panel 1 the other candidate, vB x vA, dark and\n"
      "dashed, behind the triangle); the digits 0 1 2 number the corners P0 P1 P2; the axes x red, y green,\n"
      "z blue (negative halves dashed). The panels sit side by side, or one above the other when the\n"
      "image is tall (min(W/3, H) < min(W, H/3)). Drawn without GL, with the scan converter of Assignment 1;\n"
      "`cglab gui homework` shows the same figure live, one step at a time.");
  parser.flag("--json", "print one JSON object (keys as the worked text names them) instead of the worked text")
      .flag("--questions", "print the questions only, without the answers (for instructors)")
      .option("--figure", "OUT.png", "draw the figure into a PNG (written atomically) instead of printing")
      .option("--size", "WxH",
              "the figure's size (default " + std::to_string(homework::kFigureWidth) + "x" +
                  std::to_string(homework::kFigureHeight) + ")")
      .flag("-q", "with --figure: do not say on stderr where it was written");
  if (!parser.parse(args)) return 0;
  if (parser.has("--json") + parser.has("--questions") + parser.has("--figure") > 1)
    parser.fail("choose one of --json, --questions and --figure");
  if (!parser.has("--figure") && (parser.has("--size") || parser.has("-q")))
    parser.fail("--size and -q go with --figure");
  if (parser.has("--questions")) {
    write_standard_output(homework::questions_text());
    return 0;
  }
  if (parser.has("--figure")) {
    const std::string path = parser.get("--figure");
    OutputFiles outputs;
    const OutputFiles::Id png = outputs.add(path);  // checked before any drawing
    const auto [width, height] = parser.get_size("--size", {homework::kFigureWidth, homework::kFigureHeight},
                                                 homework::kFigureMinHeight, kMaxImageSide);
    if (width < homework::kFigureMinWidth)
      parser.fail("--size: the figure needs a width of at least " + std::to_string(homework::kFigureMinWidth));
    outputs.stage(png, encode_png(homework::draw_figure(homework::solve(), width, height)));
    outputs.commit();
    if (!parser.has("-q"))
      std::fprintf(stderr, "cglab: wrote the homework figure to %s\n", escape_for_message(path).c_str());
    return 0;
  }
  const homework::Solution solution = homework::solve();
  const std::string out = parser.has("--json") ? homework::to_json(solution) + "\n" : homework::worked_text(solution);
  write_standard_output(out);
  return 0;
}

}  // namespace cglab
