// Folders that cglab keeps for itself (the SPD scene cache, the settings folder; docs/hardening.md
// "Files cglab opens on its own"): made with mode 0700 and, made now or found, checked to be the
// user's own before anything in them is read or written — a real folder (not a symbolic link),
// owned by this user, writable by nobody else — as XDG_RUNTIME_DIR users check theirs. Without it,
// another user could plant the folder (the cache falls back to $TMPDIR/cglab-UID/ when there is no
// home) with links, FIFOs or scenes of their choosing.
#pragma once

#include <filesystem>

namespace cglab {

// Creates `folder` and the folders between it and `owned_from` (an ancestor of `folder`, or
// `folder` itself: the first level that is cglab's) with mode 0700 where they are missing;
// folders above `owned_from` are created with the usual mode. Then checks `owned_from` and every
// level below it down to `folder`. Throws cglab::Error naming the folder and what is wrong with
// it ("is not private: owned by user 1001, not 1000").
void ensure_private_folder(const std::filesystem::path& folder, const std::filesystem::path& owned_from);

}  // namespace cglab
