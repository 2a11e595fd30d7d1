// `cglab grade LAB --student LIB.so [--seed N] [--cases FILE] [--json OUT.json]`
// (docs/exercises.md): grades a student's library against cglab's references. Exit 0 when every
// case passes, 1 when any fails (a crash, hang, NaN or "not implemented" is a failed case), 2 for
// a usage error (a bad case file included: it is the grader's input, not the student's).
#include <sys/stat.h>

#include <cstdio>

#include "app/args.h"
#include "core/output_file.h"
#include "core/standard_output.h"
#include "core/suggest.h"
#include "exercise/grader.h"

namespace cglab {

int run_grade_command(std::span<const std::string> args) {
  ArgParser parser("grade", "grade LAB --student LIB.so [--seed N] [--cases FILE] [--json OUT.json]",
                   "Grade a student's library (built from `cglab exercise init`) against cglab's references:\n"
                   "the spec's cases and seeded random ones (or FILE's cases), one line per case, the first\n"
                   "mismatch explained. The library runs in a child process with a time and memory limit.\n"
                   "Exit 0: every case passed; 1: some failed; 2: usage error. --json writes Gradescope's\n"
                   "results.json. Labs: " +
                       exercise::lab_names() + ". See docs/exercises.md.");
  parser.positional("LAB", "the lab: " + exercise::lab_names())
      .option("--student", "LIB.so", "the student's shared library")
      .option("--seed", "N", "seed of the random cases (default 1)")
      .option("--cases", "FILE", "grade the cases of FILE instead (format: docs/exercises.md)")
      .option("--json", "OUT.json", "also write Gradescope's results.json")
      .option("--time-limit", "SECONDS", "time limit of one case (default 2)")
      .option("--memory", "MIB", "address-space limit of the student's process (default 1024)")
      .option("--runner", "PATH", "the child-process program (default: cglab-exercise-runner beside cglab)");
  add_quiet_option(parser);
  if (!parser.parse(args)) return 0;
  exercise::GradeOptions options;
  const std::string lab = *parser.positional_value("LAB");
  if (const auto parsed = exercise::parse_lab(lab)) {
    options.lab = *parsed;
  } else {
    std::vector<std::string> names;
    for (const auto l : exercise::all_labs()) names.emplace_back(exercise::lab_name(l));
    parser.fail("unknown lab '" + lab + "'" + did_you_mean(lab, names) +
                "; labs with exercises: " + exercise::lab_names());
  }
  if (!parser.has("--student")) parser.fail("missing --student LIB.so");
  options.library = parser.get("--student");
  struct stat info {};
  if (stat(options.library.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
    parser.fail("--student " + options.library + ": no such file");
  if (options.library.find('/') == std::string::npos) options.library = "./" + options.library;  // not a dlopen search
  if (parser.has("--seed")) {
    const auto seed = parse_integer(parser.get("--seed"), 0, (1ll << 62));
    if (!seed) parser.fail("--seed must be an integer from 0 to 2^62, not '" + parser.get("--seed") + "'");
    options.seed = static_cast<std::uint64_t>(*seed);
  }
  options.cases_file = parser.get("--cases");
  options.runner = parser.get("--runner");
  options.case_seconds = parser.get_double("--time-limit", 2);
  if (!(options.case_seconds > 0 && options.case_seconds <= 600))
    parser.fail("--time-limit must be in (0, 600] seconds");
  options.memory_mib = parser.get_int("--memory", 1024, 16, 1 << 20);
  const std::string json_path = parser.get("--json");
  if (!json_path.empty()) check_output_path(json_path);
  std::vector<exercise::GradeCase> cases;
  try {
    cases = exercise::grade_cases(options);  // a bad case file is refused before the student's code runs
  } catch (const Error& error) {
    throw UsageError(error.what());
  }
  const exercise::GradeReport report = exercise::grade(options);
  write_standard_output(exercise::text_report(report));
  if (!json_path.empty()) {
    write_output_file(json_path, exercise::results_json(report));
    report_written(parser, {json_path});
  }
  return report.all_passed() ? 0 : 1;
}

}  // namespace cglab
