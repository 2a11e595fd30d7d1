// Scene files (docs/reference.md grammar): a good file read completely, and every bad input the
// contract lists refused with FILE:LINE naming the physical line.
#include <gtest/gtest.h>

#include "raytrace/nff_parser.h"
#include "raytrace/scene_helpers.h"
#include "raytrace/scene_parser.h"

using namespace cglab;
using namespace cglab::raytrace;

namespace {

Scene parse(const std::string& text) { return cglab::raytrace::testing::parse(text, "s.scene"); }

// Expects the text to be refused at `line` with a message containing `fragment`.
void expect_error(const std::string& text, int line, const std::string& fragment) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.scene");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

const std::string kHead = "image 4 3\nfrustum -1 1 -1 1 1\nmaterial m kd 1 1 1\n";

}  // namespace

TEST(RaytraceSceneParser, ReadsEveryStatement) {
  const Scene s = parse(
      "# a comment line\n"
      "image 64 48   # trailing comment\n"
      "\n"
      "frustum -0.5 0.5 -0.375 0.375 1\n"
      "lookat 0 1 5  0 0 0  0 1 0\n"
      "background 0.1 0.2 0.3\n"
      "ambient 0.2 0.2 0.2\n"
      "light 5 5 5 1 0.5 0.25\n"
      "material red ka 0.1 0 0 kd 0.8 0 0 ks 0.5 0.5 0.5 shininess 20 reflect 0.25 transmit 0.5 1.5\n"
      "material plain\n"
      "sphere 0 0 0 1 red\n"
      "plane 0 2 0 -2 plain\n"
      "triangle 0 0 0 1 0 0 0 1 0 red\n");
  EXPECT_EQ(s.camera.width, 64);
  EXPECT_EQ(s.camera.height, 48);
  EXPECT_DOUBLE_EQ(s.camera.top, 0.375);
  EXPECT_EQ(s.camera.eye, Vec3d(0, 1, 5));
  EXPECT_EQ(s.background, Vec3d(0.1, 0.2, 0.3));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].intensity, Vec3d(1, 0.5, 0.25));
  ASSERT_EQ(s.materials.size(), 2u);
  const Material& red = s.materials[0];
  EXPECT_EQ(red.kd, Vec3d(0.8, 0, 0));
  EXPECT_DOUBLE_EQ(red.shininess, 20);
  EXPECT_DOUBLE_EQ(red.reflect, 0.25);
  EXPECT_DOUBLE_EQ(red.transmit, 0.5);
  EXPECT_DOUBLE_EQ(red.ior, 1.5);
  const Material& plain = s.materials[1];  // the contract's defaults
  EXPECT_EQ(plain.ka, Vec3d(0, 0, 0));
  EXPECT_DOUBLE_EQ(plain.shininess, 1);
  EXPECT_DOUBLE_EQ(plain.ior, 1);
  // Ids in file order across the three kinds; the plane normalized with D scaled alike.
  EXPECT_EQ(s.spheres[0].object, 1u);
  EXPECT_EQ(s.planes[0].object, 2u);
  EXPECT_EQ(s.triangles[0].object, 3u);
  EXPECT_EQ(s.planes[0].normal, Vec3d(0, 1, 0));
  EXPECT_DOUBLE_EQ(s.planes[0].offset, -1);
  EXPECT_EQ(s.object_count, 3u);
}

TEST(RaytraceSceneParser, DefaultsWithoutOptionalStatements) {
  const Scene s = parse("image 2 2\nfrustum -1 1 -1 1 1\n");
  EXPECT_EQ(s.camera.eye, Vec3d(0, 0, 0));
  EXPECT_EQ(s.camera.center, Vec3d(0, 0, -1));
  EXPECT_EQ(s.camera.up, Vec3d(0, 1, 0));
  EXPECT_EQ(s.background, Vec3d(0, 0, 0));
  EXPECT_EQ(s.ambient, Vec3d(0, 0, 0));
}

TEST(RaytraceSceneParser, DegenerateTriangleIsAcceptedWithWarning) {
  const Scene s = parse(kHead + "triangle 0 0 0 1 1 1 2 2 2 m\n");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("s.scene:4:"), std::string::npos);
  EXPECT_EQ(s.object_count, 1u);
}

TEST(RaytraceSceneParser, ErrorsNameFileAndLine) {
  expect_error(kHead + "cube 1 2 3\n", 4, "unknown keyword 'cube'");
  expect_error(kHead + "sphere 0 0 0 m\n", 4, "takes 5 values");
  expect_error(kHead + "sphere 0 0 0 1 2 m\n", 4, "takes 5 values");
  expect_error(kHead + "sphere 0 0 0 1 nope\n", 4, "undefined material 'nope'");
  expect_error(kHead + "material m kd 1 0 0\n", 4, "material 'm' redefined");
  expect_error(kHead + "image 4 3\n", 4, "second 'image'");
  expect_error(kHead + "frustum -1 1 -1 1 1\n", 4, "second 'frustum'");
  expect_error(kHead + "lookat 0 0 0 0 0 -1 0 1 0\nlookat 0 0 0 0 0 -1 0 1 0\n", 5, "second 'lookat'");
  expect_error(kHead + "sphere 0 0 0 0 m\n", 4, "radius must be > 0");
  expect_error(kHead + "sphere 0 0 0 -1 m\n", 4, "radius must be > 0");
  expect_error(kHead + "material n shininess -1\n", 4, "shininess must not be negative");
  expect_error(kHead + "material n kd 1 1\n", 4, "takes 3 values");
  expect_error(kHead + "material n kd 1 1 1 kd 1 1 1\n", 4, "given twice");
  expect_error(kHead + "material n glow 1\n", 4, "unknown material key 'glow'");
  expect_error(kHead + "material n transmit 0.5 0\n", 4, "index of refraction");
  expect_error(kHead + "material n kd 1 -1 1\n", 4, "must not be negative");
  expect_error(kHead + "sphere nan 0 0 1 m\n", 4, "finite number");
  expect_error(kHead + "sphere inf 0 0 1 m\n", 4, "finite number");
  expect_error(kHead + "sphere 1e999 0 0 1 m\n", 4, "finite number");
  expect_error(kHead + "plane 0 0 0 1 m\n", 4, "normal must not be zero");
  expect_error(kHead + "plane 0 0 1e-300 -5e118 m\n", 4, "not a finite number");  // D/|n| overflows
  expect_error(kHead + "light 0 0 0 1 1\n", 4, "takes 6 values");
  expect_error(kHead + "lookat 1 1 1 1 1 1 0 1 0\n", 4, "must differ");
  expect_error(kHead + "lookat 0 0 0 0 1 0 0 1 0\n", 4, "not parallel");
  expect_error("image 1 3\n", 1, "image width");
  expect_error("image 4 3.5\n", 1, "image height");
  expect_error("image 4 3\nfrustum -1 1 -1 1 0\n", 2, "must be > 0");
  expect_error("image 4 3\nfrustum 1 1 -1 1 1\n", 2, "L and R must differ");
  expect_error("image 4 3\n# only a comment\n", 1, "missing required 'frustum");  // at the last statement
  expect_error("frustum -1 1 -1 1 1\n\n\n", 1, "missing required 'image");
  // Physical line numbers count comments and blank lines.
  expect_error("# c\n\nimage 4 3\n  # c\nfrustum -1 1 -1 1 1\n\nbogus\n", 7, "unknown keyword");
}

TEST(SceneParser, ARedefinedMaterialsLongNameIsCutInTheMessage) {
  const std::string name(100000, 'n');
  const std::string text = kHead + "material " + name + " kd 1 1 1\nmaterial " + name + " kd 1 0 0\n";
  try {
    parse(text);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 300u) << "the whole name was echoed";
    EXPECT_NE(e.message().find("redefined"), std::string::npos) << e.what();
  }
}

TEST(RaytraceNffParser, ReadsEntitiesAndMapsTheView) {
  TextInput in = TextInput::from_string("t.nff",
                                        "b 0.1 0.2 0.3\n"
                                        "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 90\nhither 1\nresolution 11 11\n"
                                        "l 1 2 3\nl 4 5 6 0.5 0.5 0.5\n"
                                        "f 1 0.5 0 0.8 0.2 30 0.1 1.3\n"
                                        "s 0 0 0 1\n"
                                        "c 0 0 0 1 0 1 0 0.5\n"
                                        "p 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                                        "pp 3 0 0 0 0 0 1 1 0 0 0 0 1 0 1 0 0 0 1\n");
  const Scene s = parse_nff(in);
  EXPECT_DOUBLE_EQ(s.camera.top, 1.0);  // tan(45°): the angle spans the outer pixel centers
  EXPECT_DOUBLE_EQ(s.camera.right, 1.0);
  EXPECT_EQ(s.camera.width, 11);
  ASSERT_EQ(s.lights.size(), 2u);
  const double level = std::sqrt(2.0) / 4;  // sqrt(#lights) / (2·#lights)
  EXPECT_DOUBLE_EQ(s.lights[0].intensity.x, level);
  EXPECT_DOUBLE_EQ(s.lights[1].intensity.x, 0.5 * level);
  EXPECT_DOUBLE_EQ(s.ambient.y, level);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.kd, Vec3d(0.8, 0.4, 0));
  EXPECT_DOUBLE_EQ(m.reflect, 0.2);
  EXPECT_DOUBLE_EQ(m.transmit, 0.1);
  EXPECT_DOUBLE_EQ(m.ior, 1.3);
  EXPECT_EQ(s.spheres.size(), 1u);
  EXPECT_EQ(s.cones.size(), 1u);
  ASSERT_EQ(s.triangles.size(), 3u);  // the square in two, the patch in one
  EXPECT_EQ(s.triangles[0].object, 3u);
  EXPECT_EQ(s.triangles[1].object, 3u);
  EXPECT_TRUE(s.triangles[2].smooth);
  EXPECT_EQ(s.object_count, 4u);
}

TEST(RaytraceNffParser, ErrorsNameFileAndLine) {
  const std::string view = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\n";
  auto expect_nff_error = [](const std::string& text, int line, const std::string& fragment) {
    TextInput in = TextInput::from_string("t.nff", text);
    try {
      parse_nff(in);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    }
  };
  expect_nff_error(view + "s 0 0 0 1\n", 8, "before any 'f'");
  expect_nff_error(view + "f 1 1 1 1 0 1 0 1\nq 1\n", 9, "unknown NFF entity 'q'");
  expect_nff_error(view + "f 1 1 1 1 0 1 0 1\np 3\n0 0 0\n1 0 0\n", 11, "unexpected end of file");
  expect_nff_error(view + "f 1 1 1 1 0 1 0 1\np 3\n0 0 0\n1 x 0\n0 1 0\n", 11, "found 'x'");
  expect_nff_error(view + "f 1 1 1 1 0 1 0 1\np 2\n", 9, "vertex count");
  expect_nff_error("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 200\nhither 1\nresolution 8 8\n", 5, "angle");
  expect_nff_error("v\nfrom 0 0 5\nat 0 0 0\nup 0 0 1\nangle 45\nhither 1\nresolution 8 8\n", 4, "not parallel");
  expect_nff_error("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nhither 1\n", 5, "expected 'angle'");
  expect_nff_error("b 0 0 0\n", 1, "missing 'v'");
}
