// Fuzz target for the contract's scene files (raytrace/scene_parser.h): the reader on arbitrary text must give a scene
// within the format's rules or refuse it with FILE:LINE; a scene it gives is traced (scene_checks.h).
#include "raytrace/scene_parser.h"
#include "scene_checks.h"

using namespace cglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  fuzz::expect_success_or_refusal(text, "fuzz.scene", [&] {
    TextInput input = TextInput::from_string("fuzz.scene", std::string(text));
    const raytrace::Scene scene = raytrace::parse_scene(input);
    fuzz::check_scene(scene);
    fuzz::trace_a_few_rays(scene);
  });
  return 0;
}
