// The panel's live tree of the matrix stack, shared by the rotations and flight
// labs: a MatrixStackTrace (labs/matrix_stack_trace.h) drawn as ImGui tree nodes — each
// glPushMatrix opens a level and its glPopMatrix closes it, each transform call is a row that
// shows its own matrix when picked, each node a row that shows the modelview there, as the trace
// composed it and as GL reported it (glGetFloatv), with their largest difference.
#pragma once

#include <string>

#include "core/math/mat.h"
#include "labs/matrix_stack_trace.h"

namespace cglab {

// The four rows of a matrix as ImGui text lines; compact: two decimals, narrower columns.
void matrix_text(const Mat4d& m, bool compact = false);
// `selected` is the picked step's index (the view keeps it); -1 picks `default_node`'s step. The
// tree scrolls in a region `height` points high (0: the rest of the window).
void matrix_stack_tree(const MatrixStackTrace& trace, int& selected, const std::string& default_node,
                       float height = 260);

}  // namespace cglab
