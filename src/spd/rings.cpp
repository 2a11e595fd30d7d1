// PLACEHOLDER: replaced by the real generator before this lands.
#include "core/error.h"
#include "spd/generators.h"

namespace cglab::spd {

void write_rings(NffWriter&, int) { throw Error("spd: rings is not written yet"); }

}  // namespace cglab::spd
