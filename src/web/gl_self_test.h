// `index.html?selftest=gl`: checks of the browser's legacy-GL shim (src/gl/web/) that no lab's
// picture covers, each against what the GL 2.1 specification says the pixels or the state must be
// (not against the shim's own output): state calls inside a display list recorded rather than run
// at once (GL_COMPILE, GL_COMPILE_AND_EXECUTE), GL_FLAT's provoking vertices for triangles, quads,
// quad strips and polygons, and glReadPixels(GL_DEPTH_COMPONENT) reading the depth drawn.
#pragma once

namespace cglab::web {

// Draws into a small canvas, prints "PASS name" / "FAIL name: detail" per check and a summary
// line; returns the number of failed checks.
int run_gl_self_test();

}  // namespace cglab::web
