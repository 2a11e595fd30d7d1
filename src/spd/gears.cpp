// PLACEHOLDER: replaced by the real generator before this lands.
#include "core/error.h"
#include "spd/generators.h"

namespace cglab::spd {

void write_gears(NffWriter&, int) { throw Error("spd: gears is not written yet"); }

}  // namespace cglab::spd
