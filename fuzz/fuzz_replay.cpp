// Fuzz target for replay files (`--replay FILE`, app/lab_session.h): read_replay on arbitrary
// bytes, validate_replay, then every event applied to a lab's controls as the frame loop does.
// Frames must come out non-decreasing, every event must be a "set ..." or "action ..." the
// controls either apply or refuse with a cglab::Error, and none that validation accepted may be
// refused.
#include "app/lab_session.h"
#include "fuzz_support.h"

using namespace cglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file(".replay");
  const std::string_view bytes = fuzz::as_text(data, size);
  const std::string& path = file.write(bytes);
  fuzz::expect_success_or_refusal(bytes, path, [&] {
    const std::vector<ReplayEvent> events = read_replay(path);
    double dt = 0.01;
    int count = 5;
    bool paused = false;
    Vec3d wind{0, 0, 0};
    int clicks = 0;
    Controls controls;
    controls.number("dt", &dt, 1e-6, 1, "time step");
    controls.integer("count", &count, 1, 100000, "particles");
    controls.boolean("paused", &paused, "pause");
    controls.vector3("wind", &wind, -100, 100, "wind");
    controls.action("clear", "c", "clear", [&] { clicks = 0; });
    controls.action_with_argument("click", "X,Y", "a click", [&](std::string_view) { ++clicks; });
    // Validation is all-or-nothing before the first frame: when it passes, every event applies.
    bool valid = true;
    try {
      validate_replay(path, events, controls, {false, -1});
    } catch (const InputError& e) {
      fuzz::require(e.file() == path && e.line() >= 1, "validate_replay names no line of the replay");
      valid = false;
    }
    long long previous = 0;
    for (const ReplayEvent& e : events) {
      fuzz::require(e.frame >= previous, "replay frames decrease");
      previous = e.frame;
      fuzz::require(e.event.rfind("set ", 0) == 0 || e.event.rfind("action ", 0) == 0,
                    "unexpected event '" + e.event + "'");
      try {
        apply_event(controls, e.event);
      } catch (const InputError&) {
        fuzz::violated("apply_event threw an InputError (it has no file to name)");
      } catch (const Error&) {
        fuzz::require(!valid, "an event that validate_replay accepted was refused when applied");
      }
    }
  });
  return 0;
}
