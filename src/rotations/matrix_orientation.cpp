// See matrix_orientation.h.
#include "rotations/matrix_orientation.h"

#include "core/math/rotation_repair.h"

namespace cglab::rotations {

double MatrixOrientation::drift() const { return orthonormality_error(matrix_); }

// The nearest rotation (polar factor), which spreads the correction over all three columns.
void MatrixOrientation::repair() { matrix_ = reorthonormalized(matrix_); }

}  // namespace cglab::rotations
