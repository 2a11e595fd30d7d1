// The ImGui panel generated from a lab's Controls: one widget per parameter, one button per
// action (with its key), a reset button. Labs add their own widgets in Lab::panel().
#pragma once

#include "core/controls.h"

namespace cglab {

void draw_controls_panel(Controls& controls);
// Key names as Action::key spells them, for the help overlay and buttons' tooltips.
void draw_key_help(const Controls& controls);
// A collapsing header that is a boolean parameter's switch: open exactly while `shown`, and a
// click invokes the `toggle` action (so the key, --set, a recording and the panel are one switch).
// Returns whether it is open.
bool parameter_header(Controls& controls, const char* title, bool shown, const char* toggle);

}  // namespace cglab
