// Test helper: whether this test program was built with AddressSanitizer (the asan and fuzz
// presets), for the few tests that size a workload by wall time: a sanitized cglab runs several
// times slower.
#pragma once

namespace cglab::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace cglab::testing
