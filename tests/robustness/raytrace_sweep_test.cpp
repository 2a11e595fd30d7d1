// Robustness of ray casting: scenes with degenerate triangles, zero-radius spheres and
// coincident objects. Zero or negative radii are refused by the reader with FILE:LINE; degenerate
// triangles are accepted with a warning and never hit; tiny and huge (finite) sizes render
// without NaN; and duplicating every object in place — coincident surfaces, the classic source of
// self-shadowing "acne" — must leave every pixel's color exactly as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "raytrace/accelerator.h"
#include "raytrace/nff_parser.h"
#include "raytrace/renderer.h"
#include "raytrace/scene_helpers.h"
#include "raytrace/scene_parser.h"

using namespace cglab;
using namespace cglab::raytrace;

namespace {

using cglab::raytrace::testing::parse;
using cglab::raytrace::testing::render_scene;

// Pixel (i, j) of two renders, compared as the 8-bit values a picture of them would hold.
void expect_same_pixel(const RenderResult& a, const RenderResult& b, int i, int j) {
  const Vec3d ca = a.frame.color(i, j), cb = b.frame.color(i, j);
  EXPECT_EQ(to_byte(ca.x), to_byte(cb.x)) << "pixel " << i << "," << j;
  EXPECT_EQ(to_byte(ca.y), to_byte(cb.y)) << "pixel " << i << "," << j;
  EXPECT_EQ(to_byte(ca.z), to_byte(cb.z)) << "pixel " << i << "," << j;
}

void expect_no_nan(const RenderResult& r) {
  for (int j = 0; j < r.frame.height; ++j)
    for (int i = 0; i < r.frame.width; ++i) {
      const Vec3d c = r.frame.color(i, j);
      ASSERT_FALSE(std::isnan(c.x) || std::isnan(c.y) || std::isnan(c.z)) << "pixel " << i << "," << j;
    }
}

const std::string kHeader =
    "image 24 24\nfrustum -1 1 -1 1 1\nlookat 0 1 6  0 0 0  0 1 0\nambient 0.1 0.1 0.1\nlight 4 6 5 1 1 1\nlight -5 3 "
    "2 0.5 0.5 0.5\n"
    "material red ka 1 0 0 kd 0.7 0.1 0.1 ks 0.5 0.5 0.5 shininess 30\n"
    "material mirror kd 0.1 0.1 0.1 ks 0.8 0.8 0.8 shininess 100 reflect 0.6\n"
    "material glass kd 0.05 0.05 0.05 transmit 0.8 1.5 reflect 0.1\n";

TEST(RobustnessRaytrace, ZeroAndNegativeRadiusSpheresAreRefusedWithTheirLine) {
  for (const std::string radius : {"0", "-0", "0.0e10", "-1", "-1e-300"}) {
    try {
      parse("image 4 4\nfrustum -1 1 -1 1 1\nmaterial m\n\n# a comment line\nsphere 0 0 -3 " + radius + " m\n");
      ADD_FAILURE() << "radius " << radius << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "t.scene");
      EXPECT_EQ(e.line(), 6) << e.what();
    }
  }
  TextInput nff = TextInput::from_string(
      "t.nff", "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 4 4\nf 1 0 0 1 0 1 0 1\ns 0 0 0 0\n");
  EXPECT_THROW(parse_nff(nff), InputError);
}

TEST(RobustnessRaytrace, DegenerateTrianglesAreWarnedAboutAndNeverHit) {
  const Scene scene = parse(kHeader +
                            "background 0.2 0.3 0.4\n"
                            "triangle -1 -1 0  0 0 0  1 1 0 red\n"            // collinear
                            "triangle 0 0 0  0 0 0  1 1 1 red\n"              // two vertices coincide
                            "triangle 0.5 0.5 0  0.5 0.5 0  0.5 0.5 0 red\n"  // a point
                            "triangle -2 0 0  2 0 0  0 0 0 mirror\n");        // collinear, facing the eye edge-on
  EXPECT_EQ(scene.warnings.size(), 4u);
  const RenderResult r = render_scene(scene);
  expect_no_nan(r);
  for (int j = 0; j < r.frame.height; ++j)
    for (int i = 0; i < r.frame.width; ++i) {
      EXPECT_EQ(r.frame.ids[r.frame.index(i, j)], 0u) << "pixel " << i << "," << j;
      const Vec3d c = r.frame.color(i, j);
      EXPECT_EQ(c.x, 0.2);
      EXPECT_EQ(c.y, 0.3);
      EXPECT_EQ(c.z, 0.4);
    }
}

TEST(RobustnessRaytrace, TinyAndHugeObjectsRenderWithoutNan) {
  for (const std::string objects : {
           "sphere 0 0 0 1e-300 red\nsphere 0 0 0 1e-150 mirror\n", "sphere 0 0 -1e150 1e150 red\n",
           "sphere 0 0 0 1e100 glass\nsphere 0 0 0 1 mirror\n",  // the camera inside a huge glass sphere
           "triangle 0 0 0  1e-300 0 0  0 1e-300 0 red\n",       // a sliver of subnormal size
           "triangle -1e150 -1 -1e150  1e150 -1 -1e150  0 -1 1e150 mirror\nsphere 0 0 0 1 red\n",
           "triangle -1 -1 0  1 -1 0  0 1 1e-17 red\ntriangle -1 -1 0  1 -1 0  0 1 -1e-17 mirror\n",  // nearly coplanar
                                                                                                      // pair
       }) {
    const RenderResult r = render_scene(parse(kHeader + objects));
    SCOPED_TRACE(objects);
    expect_no_nan(r);
  }
}

TEST(RobustnessRaytrace, CoincidentDuplicatesLeaveEveryPixelUnchanged) {
  const std::string objects =
      "sphere 0 0 0 1 red\n"
      "sphere 1.5 0.2 -1 0.6 mirror\n"
      "sphere -1.4 0 0.5 0.5 glass\n"
      "plane 0 1 0 -1 red\n"
      "triangle -3 -1 -3  3 -1 -3  0 2.5 -3.5 mirror\n";
  const Scene once = parse(kHeader + objects);
  const Scene twice = parse(kHeader + objects + objects);
  ASSERT_EQ(twice.object_count, 2 * once.object_count);
  const RenderResult a = render_scene(once), b = render_scene(twice);
  expect_no_nan(b);
  int hits = 0;
  for (int j = 0; j < a.frame.height; ++j)
    for (int i = 0; i < a.frame.width; ++i) {
      expect_same_pixel(a, b, i, j);
      // The duplicate's id is its original's plus the object count of one copy.
      const std::uint32_t id_a = a.frame.ids[a.frame.index(i, j)], id_b = b.frame.ids[b.frame.index(i, j)];
      EXPECT_TRUE(id_b == id_a || (id_a != 0 && id_b == id_a + once.object_count)) << "pixel " << i << "," << j;
      hits += id_a != 0;
    }
  EXPECT_GT(hits, a.frame.width * a.frame.height / 4);  // the scene is really in view
}

TEST(RobustnessRaytrace, TriangleLyingInAPlaneShadesLikeThePlane) {
  const std::string plane = "plane 0 1 0 -1 red\n";
  const std::string in_plane = "triangle -50 -1 -50  50 -1 -50  0 -1 50 red\n";  // covers the visible floor
  const RenderResult a = render_scene(parse(kHeader + plane + "sphere 0 0 0 0.8 mirror\n"));
  const RenderResult b = render_scene(parse(kHeader + plane + in_plane + "sphere 0 0 0 0.8 mirror\n"));
  for (int j = 0; j < a.frame.height; ++j)
    for (int i = 0; i < a.frame.width; ++i) {
      expect_same_pixel(a, b, i, j);
    }
}

}  // namespace
