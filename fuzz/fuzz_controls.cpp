// Fuzz target for parameter and action parsing (core/controls.h) — what `--set`, `--input`, the
// replay files and the panel all go through. Input: 16 bytes giving one parameter's range, then
// one command a line: "KEY=VALUE" is a set(), "!NAME[:ARG]" an invoke(). After every command each
// parameter must hold a value of its declared range; before and after them all, its formatted
// value must be accepted back by set() (the recorder writes it so for a replay), and the defaults
// must be restorable.
#include <cstring>

#include "core/controls.h"
#include "fuzz_support.h"

using namespace cglab;

namespace {

struct LabState {
  double speed = 1.5;
  double ranged = 0;
  int count = 10;
  bool wireframe = false;
  Vec3d position{0, 1, 2};
  Vec3f tint{1, 0.5f, 0};
  int mode = 0;
  int jumps = 0;
  std::string last_goto;
};

double read_double(const std::uint8_t* data) {
  double v;
  std::memcpy(&v, data, sizeof v);
  return v;
}

// Every parameter holds a value of its declared range.
void check_ranges(const Controls& controls) {
  for (const Parameter& p : controls.parameters()) {
    switch (p.kind) {
      case ParameterKind::Number:
        fuzz::require(*p.number >= p.min && *p.number <= p.max, p.key + " out of range");
        break;
      case ParameterKind::Integer:
        fuzz::require(*p.integer >= p.min && *p.integer <= p.max, p.key + " out of range");
        break;
      case ParameterKind::Vector3:
        for (double c : {p.vector->x, p.vector->y, p.vector->z})
          fuzz::require(c >= p.min && c <= p.max, p.key + " out of range");
        break;
      case ParameterKind::Color:
        for (float c : {p.color->x, p.color->y, p.color->z}) fuzz::require(c >= 0 && c <= 1, p.key + " out of range");
        break;
      case ParameterKind::Choice:
        fuzz::require(*p.choice >= 0 && static_cast<std::size_t>(*p.choice) < p.options.size(),
                      p.key + " out of range");
        break;
      case ParameterKind::Boolean:
        break;
    }
  }
}

// Every parameter's formatted value (as the recorder writes it) is accepted back by set().
void check_round_trip(Controls& controls) {
  for (const Parameter& p : controls.parameters()) {
    const std::string formatted = p.value();
    try {
      controls.set(p.key, formatted);
    } catch (const Error& e) {
      fuzz::violated("'" + p.key + "=" + formatted + "' (its own formatted value) is refused: " + e.what());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 16) return 0;
  double lo = read_double(data), hi = read_double(data + 8);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo <= hi)) return 0;
  LabState s;
  s.ranged = lo;
  Controls controls;
  controls.number("speed", &s.speed, 0.001, 100, "a number");
  controls.number("ranged", &s.ranged, lo, hi, "a number with the fuzzer's range");
  controls.integer("count", &s.count, 0, 1000000, "an integer");
  controls.boolean("wireframe", &s.wireframe, "a flag");
  controls.vector3("position", &s.position, -1e6, 1e6, "a vector");
  controls.color("tint", &s.tint, "a color");
  controls.choice("mode", &s.mode, {"fill", "wire", "points"}, "a choice");
  controls.action("jump", "j", "an action", [&] { ++s.jumps; });
  controls.action_with_argument("goto", "X,Y", "an action with an argument",
                                [&](std::string_view a) { s.last_goto = a; });
  check_ranges(controls);
  check_round_trip(controls);

  const std::string_view commands = fuzz::as_text(data + 16, size - 16);
  std::size_t start = 0;
  while (start <= commands.size()) {
    std::size_t end = commands.find('\n', start);
    if (end == std::string_view::npos) end = commands.size();
    const std::string_view command = commands.substr(start, end - start);
    start = end + 1;
    try {
      if (!command.empty() && command[0] == '!')
        controls.invoke(command.substr(1));
      else
        controls.set(command);
    } catch (const Error&) {
      // Refused: the state must still be valid.
    }
    check_ranges(controls);
  }
  check_round_trip(controls);
  try {
    controls.reset_parameters();
  } catch (const Error& e) {
    fuzz::violated(std::string("reset_parameters refused a default: ") + e.what());
  }
  return 0;
}
