// The written homework as a lab: the GL-free model (model/homework_model.h: the
// solved homework, the step shown, the switches) joined with the view that shows its figure with
// glDrawPixels and its questions and answers in the panel (homework_view.h). Only
// app/lab_registry.cpp includes this.
#pragma once

#include <memory>

#include "labs/homework/model/homework_model.h"  // make_homework_model, the model alone
#include "labs/lab.h"

namespace cglab {

// The whole lab, for a window or a headless shot (a GL context is current).
std::unique_ptr<Lab> make_homework_lab(const LabContext& context);

}  // namespace cglab
