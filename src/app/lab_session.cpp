// See lab_session.h.
#include "app/lab_session.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "app/lab_registry.h"
#include "core/data_paths.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/profiler.h"
#include "core/suggest.h"
#include "core/text_input.h"
#include "core/thread_pool.h"
#include "core/user_folders.h"
#include "exercise/student_library.h"

namespace cglab {

std::vector<ReplayEvent> read_replay(const std::string& path) {
  TextInput in = TextInput::open(path, std::size_t(64) << 20);
  std::vector<ReplayEvent> events;
  long long last_frame = 0;
  while (auto line = in.next()) {
    const auto& t = line->tokens;
    if (!events.empty() && is_replay_end(events.back()))
      in.fail(line->number, "nothing may follow the recording's end (line " + std::to_string(events.back().line) + ")");
    const bool change =
        t.size() >= 3 && (t[1] == "set" || t[1] == "action") && (t.size() == 3 || (t.size() == 4 && t[3] == "panel"));
    const bool mouse = t.size() == 4 && t[1] == "panel";
    const bool end = t.size() == 2 && t[1] == "end";
    if (!change && !mouse && !end)
      in.fail(line->number,
              "expected 'FRAME set KEY=VALUE', 'FRAME action NAME', 'FRAME panel press|release|move X,Y' or 'FRAME "
              "end'");
    const long long frame = in.integer(*line, 0, "a frame number", 0, 1LL << 40);
    if (frame < last_frame) in.fail(line->number, "frame numbers must not decrease");
    last_frame = frame;
    std::string event =
        end ? std::string("end") : std::string(t[1]) + " " + std::string(t[2]) + (mouse ? " " + std::string(t[3]) : "");
    if (mouse) {
      try {
        parse_panel_mouse(event);
      } catch (const Error& e) {
        in.fail(line->number, e.what());
      }
    }
    events.push_back({frame, std::move(event), line->number, change && t.size() == 4});
  }
  return events;
}

bool is_replay_end(const ReplayEvent& event) { return event.event == "end"; }

long long replay_last_frame(const std::vector<ReplayEvent>& events) {
  return events.empty() ? 0 : events.back().frame;  // frames never decrease; the end comes last
}

namespace {

constexpr std::string_view kReplayHeader =
    "# cglab input recording: FRAME set KEY=VALUE | FRAME action NAME[:ARG] | FRAME panel press|release|move X,Y (a "
    "trailing 'panel': made by the panel) | FRAME end (the last frame drawn)\n";

std::string replay_line(const ReplayEvent& e) {
  return std::to_string(e.frame) + " " + e.event + (e.from_panel ? " panel" : "") + "\n";
}

}  // namespace

bool is_panel_mouse(const ReplayEvent& event) { return event.event.rfind("panel ", 0) == 0; }

PanelMouse parse_panel_mouse(std::string_view event) {
  const auto tokens = split_tokens(event);
  PanelMouse mouse;
  if (tokens.size() != 3 || tokens[0] != "panel") throw Error("expected 'panel press|release|move X,Y'");
  if (tokens[1] == "press")
    mouse.type = PanelMouse::Type::Press;
  else if (tokens[1] == "release")
    mouse.type = PanelMouse::Type::Release;
  else if (tokens[1] == "move")
    mouse.type = PanelMouse::Type::Move;
  else
    throw Error("panel mouse event '" + std::string(tokens[1]) + "': expected press, release or move");
  const auto xy = split_tokens(tokens[2], ',');
  const auto x = xy.size() == 2 ? parse_double(xy[0]) : std::nullopt,
             y = xy.size() == 2 ? parse_double(xy[1]) : std::nullopt;
  if (!x || !y || std::abs(*x) > 1e6 || std::abs(*y) > 1e6)
    throw Error("panel mouse position '" + std::string(tokens[2]) + "': expected X,Y in pixels");
  mouse.x = static_cast<float>(*x), mouse.y = static_cast<float>(*y);
  return mouse;
}

std::string format_panel_mouse(const PanelMouse& mouse) {
  const char* kind = mouse.type == PanelMouse::Type::Press     ? "press"
                     : mouse.type == PanelMouse::Type::Release ? "release"
                                                               : "move";
  char position[64];
  std::snprintf(position, sizeof position, "%.1f,%.1f", static_cast<double>(mouse.x), static_cast<double>(mouse.y));
  return std::string("panel ") + kind + " " + position;
}

void write_replay(const std::string& path, const std::vector<ReplayEvent>& events) {
  std::string out(kReplayHeader);
  for (const auto& e : events) out += replay_line(e);
  write_output_file(path, out);
}

ReplayRecorder::ReplayRecorder(const std::string& path) : file_(path) { file_.append(kReplayHeader); }

void ReplayRecorder::record(const ReplayEvent& event) {
  file_.append(replay_line(event));
  last_event_frame_ = std::max(last_event_frame_, event.frame);
}

void ReplayRecorder::finish(long long last_frame) {
  file_.append(std::to_string(std::max(last_frame, last_event_frame_)) + " end\n");
  file_.sync();
}

void apply_event(Controls& controls, const std::string& event) {
  if (event.rfind("set ", 0) == 0)
    controls.set(std::string_view(event).substr(4));
  else if (event.rfind("action ", 0) == 0)
    controls.invoke(std::string_view(event).substr(7));
  else
    throw Error("bad recorded event '" + event + "'");
}

namespace {

void check_replayed_action(const Action& action, std::string_view argument, const ReplayRules& rules) {
  const std::string path(argument);
  if (action.file_output) {
    if (!rules.allow_writes)
      throw Error("action '" + action.name + "' writes a file; a replay may run it only with --allow-writes");
    check_output_path(path);
    refuse_shipped_target(path);
  }
  if (action.file_input) {
    // Only a regular file: a FIFO would block the replay forever, a device never ends.
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
      throw Error("action '" + action.name + "': " + path + ": " + std::strerror(errno));
    if (!S_ISREG(info.st_mode)) throw Error("action '" + action.name + "': " + path + " is not a regular file");
  }
}

}  // namespace

void validate_replay(const std::string& path, const std::vector<ReplayEvent>& events, const Controls& controls,
                     const ReplayRules& rules) {
  for (const ReplayEvent& e : events) {
    if (is_replay_end(e)) continue;  // with --frames the run may stop before it, or go on after it
    try {
      if (rules.frames >= 0 && e.frame >= rules.frames)
        throw Error("frame " + std::to_string(e.frame) + " is never drawn (frames 0 to " +
                    std::to_string(rules.frames - 1) + " are; see --frames)");
      const std::string_view event(e.event);
      if (is_panel_mouse(e)) {
        parse_panel_mouse(event);
      } else if (event.rfind("set ", 0) == 0) {
        controls.check_set(event.substr(4));
      } else if (event.rfind("action ", 0) == 0) {
        const std::string_view spec = event.substr(7);
        const Action& action = controls.check_invoke(spec);
        const auto colon = spec.find(':');
        check_replayed_action(action, colon == std::string_view::npos ? std::string_view{} : spec.substr(colon + 1),
                              rules);
      } else {
        throw Error("bad recorded event '" + e.event + "'");
      }
    } catch (const InputError&) {
      throw;
    } catch (const Error& error) {
      throw InputError(path, e.line, error.what());
    }
  }
}

void apply_replay_event(const std::string& path, Controls& controls, const ReplayEvent& event) {
  try {
    apply_event(controls, event.event);
  } catch (const InputError&) {
    throw;  // names its own file (a curve file the action read, say)
  } catch (const MemoryBudgetError& error) {
    // Still over the budget (exit 2, docs/hardening.md), now naming the recorded line.
    throw MemoryBudgetError(InputError(path, event.line, error.what()).what());
  } catch (const Error& error) {
    throw InputError(path, event.line, error.what());
  }
}

const LabInfo& registered_lab(const std::string& name) {
  const LabInfo* info = find_lab(name);
  if (!info) {
    std::string list;
    std::vector<std::string> names;
    for (const auto& l : labs()) list += (list.empty() ? "" : ", ") + std::string(l.name), names.emplace_back(l.name);
    throw UsageError("unknown lab '" + name + "'" + did_you_mean(name, names) + "; labs: " + list);
  }
  return *info;
}

std::unique_ptr<LabModel> create_lab_model(const std::string& name) {
  return create_lab_model(name, app_lab_context());
}

std::unique_ptr<LabModel> create_lab_model(const std::string& name, LabContext context) {
  return registered_lab(name).create_model(std::move(context));
}

LabContext app_lab_context() {
  static Profiler profiler;
  LabContext context;
  context.paths = data_paths();
  context.profiler = &profiler;
  context.pool = &shared_thread_pool();
  context.now = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
  return context;
}

void add_student_option(ArgParser& parser) {
  parser.option("--student", "LIB.so",
                "run the lab with a student's functions (cglab exercise init; --set view=reference|student|difference; "
                "docs/exercises.md)");
}

std::optional<std::string> student_lab_problem(const std::string& lab) {
  // The labs whose models run a student's library (LabInfo::runs_student_code); the others are
  // graded by `cglab grade`.
  const LabInfo* info = find_lab(lab);
  if (info && !info->runs_student_code)
    return "the " + lab + " lab does not run students' code yet; grade it with 'cglab grade " + lab +
           " --student LIB.so'";
  return std::nullopt;
}

std::optional<std::string> student_file_problem(const std::string& library) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(library, error)) return library + ": no such file";
  return std::nullopt;
}

LabContext with_student_library(LabContext context, const std::string& library) {
  // A path with a slash, so that loading it never searches the library path.
  context.student_library = library.find('/') == std::string::npos ? "./" + library : library;
  context.student_runner = exercise::default_runner_path();
  return context;
}

LabContext app_lab_context(const ArgParser& parser, const std::string& lab) {
  LabContext context = app_lab_context();
  if (!parser.has("--student")) return context;
  if (auto problem = student_lab_problem(lab)) parser.fail("--student: " + *problem);
  const std::string library = parser.get("--student");
  if (auto problem = student_file_problem(library)) parser.fail("--student " + *problem);
  return with_student_library(std::move(context), library);
}

void add_scene_option(ArgParser& parser) {
  parser.option("--scenes", "DIR",
                "also list the scene files of DIR (before the shipped ones; also $CGLAB_SCENES=DIR:DIR...)", true);
}

void apply_scene_option(const ArgParser& parser) {
  if (!parser.has("--scenes")) return;
  DataPathInputs inputs = process_data_path_inputs();
  for (const auto& dir : parser.all("--scenes")) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) parser.fail("--scenes " + dir + ": not a folder");
    inputs.extra_scene_dirs.emplace_back(dir);
  }
  set_data_paths(resolve_data_paths(inputs));
}

void add_lab_options(ArgParser& parser) {
  add_scene_option(parser);
  parser.option("--set", "KEY=VALUE", "set a lab parameter before the first frame", true)
      .option("--input", "\"ACTION ...\"", "apply the named input actions in order", true)
      .option("--replay", "FILE", "replay a recorded input file, event by event at its frames (checked whole first)")
      .flag("--allow-writes", "let --replay run actions that write files (curve.save, config.save); refused without it")

      .flag("--list-actions", "print the lab's action names, one a line, and exit")
      .flag("--list-parameters", "print the lab's parameters (KEY=DEFAULT  help) and exit")
      .flag("--describe-markdown", "print the lab's keys, actions and parameters as Markdown tables and exit");
}

std::vector<ReplayEvent> read_validated_replay(const ArgParser& parser, const Controls& controls, long long frames) {
  if (!parser.has("--replay")) return {};
  const std::string path = parser.get("--replay");
  std::vector<ReplayEvent> events = read_replay(path);
  validate_replay(path, events, controls, {parser.has("--allow-writes"), frames});
  return events;
}

void check_record_path(const ArgParser& parser, const std::vector<std::string>& others,
                       const std::vector<ReplayEvent>& replay) {
  if (!parser.has("--record")) return;
  const std::string record = parser.get("--record");
  const auto refuse_same = [&](const std::string& other, const std::string& what) {
    if (!other.empty() && same_file(record, other))
      parser.fail("--record " + record + ": it is the same file as " + what + " " + other);
  };
  for (const auto& other : others) refuse_same(other, "the output");
  if (parser.has("--replay")) refuse_same(parser.get("--replay"), "the replay");
  // The files the run's actions read or write (open-scene:FILE, curve.save:FILE, ...).
  const auto refuse_argument = [&](std::string_view spec) {
    const auto colon = spec.find(':');
    if (colon != std::string_view::npos) refuse_same(std::string(spec.substr(colon + 1)), "the action's file");
  };
  for (const auto& list : parser.all("--input"))
    for (std::string_view spec : split_tokens(list)) refuse_argument(spec);
  for (const ReplayEvent& e : replay)
    if (e.event.rfind("action ", 0) == 0) refuse_argument(std::string_view(e.event).substr(7));
}

std::vector<ReplayEvent> apply_lab_options(const ArgParser& parser, Controls& controls, long long frames) {
  std::vector<ReplayEvent> replay = read_validated_replay(parser, controls, frames);
  apply_set_and_input(parser, controls);
  return replay;
}

void apply_set_and_input(const ArgParser& parser, Controls& controls) {
  // A bad --set or --input is wrong usage (exit 2), like any other bad option.
  for (const auto& assignment : parser.all("--set")) {
    try {
      controls.set(assignment);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      parser.fail("--set " + quote_token(assignment) + ": " + e.what());
    }
  }
  for (const auto& list : parser.all("--input")) {
    try {
      controls.invoke_all(list);
    } catch (const InputError&) {
      throw;  // an action that read a file and found it wrong: bad input, not bad usage
    } catch (const Error& e) {
      parser.fail("--input: " + std::string(e.what()));
    }
  }
}

namespace {

// Markdown tables of a lab's actions and parameters, for docs/controls.md (scripts/gen-docs.sh).
void print_markdown(const Controls& controls) {
  std::printf("| key | action | what it does |\n|---|---|---|\n");
  for (const auto& a : controls.actions()) {
    const std::string name = a.name + (a.argument.empty() ? "" : ":" + a.argument);
    std::printf("| %s | `%s` | %s |\n", a.key.empty() ? "" : ("`" + a.key + "`").c_str(), name.c_str(), a.help.c_str());
  }
  if (!controls.mouse_bindings().empty()) {
    std::printf("\n| mouse | what it does |\n|---|---|\n");
    for (const auto& m : controls.mouse_bindings()) std::printf("| %s | %s |\n", m.gesture.c_str(), m.help.c_str());
  }
  std::printf("\n| parameter | default | what it sets |\n|---|---|---|\n");
  for (const auto& p : controls.parameters())
    std::printf("| `%s` | `%s` | %s |\n", p.key.c_str(), p.default_value.c_str(), p.help.c_str());
}

}  // namespace

bool print_lab_lists(const ArgParser& parser, const Controls& controls) {
  const bool any = parser.has("--list-actions") || parser.has("--list-parameters") || parser.has("--describe-markdown");
  if (parser.has("--describe-markdown")) print_markdown(controls);
  if (parser.has("--list-actions"))
    for (const auto& a : controls.actions())
      std::printf("%s\n", (a.name + (a.argument.empty() ? "" : ":" + a.argument)).c_str());
  if (parser.has("--list-parameters"))
    for (const auto& p : controls.parameters())
      std::printf("%s=%s\t%s\n", p.key.c_str(), p.default_value.c_str(), p.help.c_str());
  return any;
}

}  // namespace cglab
