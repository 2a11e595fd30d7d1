// PLACEHOLDER: replaced by the real generator before this lands.
#include "core/error.h"
#include "spd/generators.h"

namespace cglab::spd {

void write_tree(NffWriter&, int) { throw Error("spd: tree is not written yet"); }

}  // namespace cglab::spd
