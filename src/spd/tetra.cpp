// PLACEHOLDER: replaced by the real generator before this lands.
#include "core/error.h"
#include "spd/generators.h"

namespace cglab::spd {

void write_tetra(NffWriter&, int) { throw Error("spd: tetra is not written yet"); }

}  // namespace cglab::spd
