// PLACEHOLDER: replaced by the real generator before this lands.
#include "core/error.h"
#include "spd/generators.h"

namespace cglab::spd {

void write_balls(NffWriter&, int) { throw Error("spd: balls is not written yet"); }

}  // namespace cglab::spd
