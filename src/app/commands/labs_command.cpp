// `cglab labs [--json]` — the registered labs, in launcher order: one "NAME<TAB>TITLE<TAB>DESCRIPTION"
// line each, or a JSON array. Scripts (scripts/gen-docs.sh, the web build) take the lab list from
// here, so adding a lab is its folder plus its registration line and nothing else.
#include "app/args.h"
#include "app/lab_registry.h"
#include "core/json.h"
#include "core/standard_output.h"

namespace cglab {

int run_labs_command(std::span<const std::string> args) {
  ArgParser parser("labs", "labs [--json]", "List the labs, in the launcher's order: NAME, title and one line each.");
  parser.flag("--json", "print a JSON array of {name, title, description}");
  if (!parser.parse(args)) return 0;
  std::string out;
  if (parser.has("--json")) {
    JsonWriter json;
    json.begin_array();
    for (const LabInfo& lab : labs())
      json.begin_object()
          .key("name")
          .value(lab.name)
          .key("title")
          .value(lab.title)
          .key("description")
          .value(lab.description)
          .end_object();
    out = json.end_array().str() + "\n";
  } else {
    for (const LabInfo& lab : labs()) out += std::string(lab.name) + "\t" + lab.title + "\t" + lab.description + "\n";
  }
  write_standard_output(out);
  return 0;
}

}  // namespace cglab
