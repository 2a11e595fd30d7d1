// `cglab homework [--json]` (CONTRACTS.md, "Homework"): the written homework's worked answers,
// or the contract's JSON object. The solving and the wording live in src/homework/.
#include "app/args.h"
#include "core/standard_output.h"
#include "homework/homework.h"
#include "homework/homework_report.h"

namespace cglab {

int run_homework_command(std::span<const std::string> args) {
  ArgParser parser("homework", "homework [--json]",
                   "Solve the written homework (P0 = (8,3,3), P1 = (20,3,-3), P2 = (8,12,3)) with cglab's math library.");
  parser.flag("--json", "print one JSON object (keys as the worked text names them) instead of the worked text");
  if (!parser.parse(args)) return 0;
  const homework::Solution solution = homework::solve();
  const std::string out = parser.has("--json") ? homework::to_json(solution) + "\n" : homework::worked_text(solution);
  write_standard_output(out);
  return 0;
}

}  // namespace cglab
