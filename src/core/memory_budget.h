// One memory budget for every job (docs/hardening.md "The memory budget"): before a job allocates
// what its parameters ask for — frame buffers per pixel, particles, BVH nodes per primitive — it
// estimates the bytes and refuses when they exceed the budget, naming the estimate and the flag
// that raises it. The budget is the smaller of 4 GiB and half of physical memory, unless
// `--max-memory SIZE` (any command) or CGLAB_MAX_MEMORY says otherwise. The lab's sliders and
// window sizes are clamped to the same budget.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"

namespace cglab {

// Over the budget: printed as `cglab: message`, exit status 2 (docs/hardening.md).
class MemoryBudgetError : public Error {
 public:
  using Error::Error;
};

// "512M", "4G", "1.5GiB", "100000" (bytes); K, M, G, T are powers of 1024, an optional "B" or
// "iB" may follow. nullopt for anything else, zero or beyond 2^63.
std::optional<std::uint64_t> parse_memory_size(std::string_view text);
// "1.5 GiB", "12 MiB", "512 bytes".
std::string format_memory_size(std::uint64_t bytes);

// The budget in bytes: set_memory_budget's, else CGLAB_MAX_MEMORY's (a bad value there is a
// MemoryBudgetError), else the smaller of 4 GiB and half of physical memory.
std::uint64_t memory_budget();
void set_memory_budget(std::uint64_t bytes);
// Reads --max-memory's value (a bad one is a MemoryBudgetError naming the flag).
void set_memory_budget_from_flag(std::string_view text);

// a · b, saturating at 2^64 − 1, for estimates that must not wrap.
std::uint64_t memory_product(std::uint64_t a, std::uint64_t b);
// Throws MemoryBudgetError when `estimate` exceeds the budget: "WHAT needs about 12.6 GiB, over
// the memory budget of 4 GiB (raise it with --max-memory SIZE or CGLAB_MAX_MEMORY)".
void check_memory(std::uint64_t estimate, const std::string& what);
// The largest count of items of `bytes_each` that fits the budget beside `fixed` bytes.
std::uint64_t memory_budget_count(std::uint64_t bytes_each, std::uint64_t fixed = 0);

// What one pixel of a window or headless frame costs at most: the GL color and depth buffers,
// the read-back and the PNG being encoded (4 + 4 + 4 + 4 bytes).
constexpr std::uint64_t kFrameBytesPerPixel = 16;

}  // namespace cglab
