// Fuzz target for texture loading: cglab::read_image on arbitrary bytes — PPM P3/P6 by
// cglab's own reader, PNG through stb_image. A decoded image must be within the size limits and
// hold exactly width·height·channels bytes.
#include "core/image.h"
#include "fuzz_support.h"

using namespace cglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file(".img");
  const std::string_view bytes = fuzz::as_text(data, size);
  const std::string& path = file.write(bytes);
  fuzz::expect_success_or_refusal(bytes, path, [&] {
    const Image image = read_image(path);
    fuzz::require(
        image.width >= 1 && image.height >= 1 && image.width <= kMaxImageSide && image.height <= kMaxImageSide,
        "decoded size out of range");
    fuzz::require(image.channels == 3 || image.channels == 4,
                  "decoded channel count " + std::to_string(image.channels));
    fuzz::require(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height * image.channels,
                  "pixel buffer size does not match width*height*channels");
  });
  return 0;
}
