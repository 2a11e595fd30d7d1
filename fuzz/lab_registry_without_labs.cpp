// The lab registration list for fuzz_replay, which compiles app/lab_session.cpp (the replay
// reader) alone: the real list (app/lab_registry.cpp) would link every lab and GL into a target
// that only reads replay files. No lab is registered, so registered_lab refuses every name.
#include "app/lab_registry.h"

namespace cglab {

std::span<const LabInfo> labs() { return {}; }
const LabInfo* find_lab(std::string_view) { return nullptr; }

}  // namespace cglab
