// `cglab exercise init LAB DIR` (docs/exercises.md): writes the starter project of a lab's
// exercises into DIR (refused when DIR exists and is not empty).
#include <cstdio>

#include "app/args.h"
#include "core/suggest.h"
#include "exercise/starter.h"

namespace cglab {

namespace {

exercise::Lab exercise_lab(const ArgParser& parser, const std::string& name) {
  if (const auto lab = exercise::parse_lab(name)) return *lab;
  std::vector<std::string> names;
  for (const auto lab : exercise::all_labs()) names.emplace_back(exercise::lab_name(lab));
  parser.fail("unknown lab '" + name + "'" + did_you_mean(name, names) +
              "; labs with exercises: " + exercise::lab_names());
}

}  // namespace

int run_exercise_command(std::span<const std::string> args) {
  ArgParser parser("exercise", "exercise init LAB DIR",
                   "Write the starter project of LAB's exercises into DIR (a new or empty folder):\n"
                   "CMakeLists.txt (one shared library, built against cglab's SDK with\n"
                   "cmake -S DIR -B BUILD -DCMAKE_PREFIX_PATH=PREFIX && cmake --build BUILD), LAB_exercise.c\n"
                   "(every function a stub returning \"not implemented\", its task as its comment) and\n"
                   "README.md. Labs: " +
                       exercise::lab_names() + ". See docs/exercises.md.");
  parser.positional("ACTION", "init")
      .positional("LAB", "the lab: " + exercise::lab_names())
      .positional("DIR", "the folder to write (created; must be new or empty)");
  add_quiet_option(parser);
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("ACTION") != "init")
    parser.fail("unknown action '" + *parser.positional_value("ACTION") + "' (expected: init)");
  const auto lab = exercise_lab(parser, *parser.positional_value("LAB"));
  const std::string folder = *parser.positional_value("DIR");
  exercise::write_starter(lab, folder);
  std::vector<std::string> written;
  for (const auto& file : exercise::starter_files(lab)) written.push_back(folder + "/" + file.name);
  report_written(parser, written);
  return 0;
}

}  // namespace cglab
