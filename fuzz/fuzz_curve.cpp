// Fuzz target for curve files (curves/curve_file.h): n >= 3 sets of the same count of finite
// numbers, or a FILE:LINE refusal. What is read must survive format_curve_text and a second
// reading unchanged (the %.17g round trip the lab's editor relies on).
#include <cmath>

#include "curves/curve_file.h"
#include "fuzz_support.h"

using namespace cglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  fuzz::expect_success_or_refusal(text, "fuzz.curve", [&] {
    const curves::ValueSets sets = curves::parse_curve_text("fuzz.curve", std::string(text));
    fuzz::require(sets.size() >= 3, "fewer than 3 value sets accepted");
    for (const auto& set : sets) {
      fuzz::require(!set.empty() && set.size() == sets[0].size(), "value sets of different sizes accepted");
      for (double v : set) fuzz::require(std::isfinite(v), "non-finite value accepted");
    }
    const std::string formatted = curves::format_curve_text(sets, "round trip");
    curves::ValueSets again;
    try {
      again = curves::parse_curve_text("formatted.curve", formatted);
    } catch (const Error& e) {
      fuzz::violated(std::string("format_curve_text wrote what parse_curve_text refuses: ") + e.what());
    }
    fuzz::require(again == sets, "format_curve_text does not round-trip");
  });
  return 0;
}
