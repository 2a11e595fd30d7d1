// See matrix_orientation.h.
#include "rotations/matrix_orientation.h"

#include "rotations/drift.h"

namespace cglab::rotations {

double MatrixOrientation::drift() const { return orthonormality_error(matrix_.linear()); }

void MatrixOrientation::repair() { matrix_ = orthonormalized(matrix_); }

}  // namespace cglab::rotations
