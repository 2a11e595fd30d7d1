// Drift of stored rotations: after many multiplications, round-off makes a stored rotation
// matrix slightly non-orthonormal and a stored quaternion slightly non-unit (Assignment 2's last
// hint). These measure how far they have wandered and pull them back.
// (core/math has no rotation-repair helpers yet; if it grows them, these should forward there.)
#pragma once

#include "core/math/mat.h"
#include "core/math/quat.h"

namespace cglab::rotations {

// Largest |(RᵀR − I)ᵢⱼ| of the upper-left 3×3: 0 for an exact rotation; ~1e-16 per input in double.
double orthonormality_error(const Mat3d& r);
// |‖q‖ − 1|: 0 for an exact unit quaternion.
double unit_error(const Quatd& q);

// Nearest-in-spirit rotation by Gram–Schmidt on the columns (x kept, y made orthogonal to it,
// z = x × y), the classic re-orthonormalisation; the 4th row and column are left unchanged.
Mat4d orthonormalized(const Mat4d& m);

}  // namespace cglab::rotations
