// Atomic output: every file cglab writes appears whole or not at all — written to a temporary
// file beside the target, flushed, then renamed over it (rename is atomic within a directory).
#pragma once

#include <string>
#include <string_view>

namespace cglab {

// Throws cglab::Error naming the path if any step fails; the temporary file is removed then.
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace cglab
