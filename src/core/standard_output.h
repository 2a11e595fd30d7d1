// Standard output, checked: a write to stdout that fails — a full disk, a closed
// descriptor, an error only reported when the buffer is flushed or the stream closed — ends the
// command with `cglab: cannot write to standard output: REASON` and exit status 1, never a silent 0.
#pragma once

#include <string_view>

namespace cglab {

// Called first thing in main: when stdout is not a terminal, gives it a 1 MiB buffer, so that what
// printf writes reaches the file descriptor at flush time, where the failure's reason is still in
// errno (stdio keeps only a sticky error flag for a failure inside printf).
void prepare_standard_output();
// Writes `bytes` through stdio's stdout; throws cglab::Error on failure. Streaming commands call it
// per chunk so that they stop at the first failed write.
void write_standard_output(std::string_view bytes);
// Flushes and closes stdout; throws cglab::Error if that or any earlier stdout write failed. main
// calls it once, after the command, so every printf to stdout is covered.
void close_standard_output();

}  // namespace cglab
