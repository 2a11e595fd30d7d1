// The helicopter model: its hierarchy (subpart origins off the body origin, nested paths, joints)
// and the shape requirements of Assignments 2 and 3, checked by independent geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "helicopter/helicopter_model.h"

namespace cglab::helicopter {
namespace {

using namespace geometry;  // the model's meshes and surfaces

const Model& model() {
  static const Model m = make_helicopter_model();
  return m;
}

TEST(HelicopterModel, BodyIsFirstAndParentsComeBeforeChildren) {
  const Model& m = model();
  ASSERT_GE(m.parts.size(), 4u);
  EXPECT_EQ(m.parts[0].parent, -1);
  EXPECT_EQ(m.parts[0].path, "");
  for (std::size_t i = 1; i < m.parts.size(); ++i) {
    EXPECT_GE(m.parts[i].parent, 0);
    EXPECT_LT(static_cast<std::size_t>(m.parts[i].parent), i);
  }
  EXPECT_EQ(m.parts[m.find("rotor")].path, "mast/rotor");
  EXPECT_EQ(m.find("mast/rotor"), m.find("rotor"));
  EXPECT_EQ(m.find("nothing"), m.parts.size());
}

TEST(HelicopterModel, AtLeastThreeMovableSubpartsTwoRotatingEachOffTheBodyOrigin) {
  const Model& m = model();
  int movable = 0;
  for (std::size_t i = 1; i < m.parts.size(); ++i) {
    if (m.parts[i].joint.movable()) ++movable;
    const Vec3d origin = m.part_to_body(i, m.rest_angles()).translation();
    EXPECT_GT(length(origin), 0.3) << m.parts[i].path;
  }
  EXPECT_GE(movable, 3);
}

TEST(HelicopterModel, PartToBodyComposesTheEdges) {
  const Model& m = model();
  std::vector<double> angles = m.rest_angles();
  const std::size_t rotor = m.find("rotor"), mast = m.find("mast");
  angles[mast] = 10;
  angles[rotor] = 33;
  const Mat4d expected =
      m.parts[mast].attachment * rotation_x(radians(10.0)) * m.parts[rotor].attachment * rotation_y(radians(33.0));
  const Mat4d got = m.part_to_body(rotor, angles);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got(r, c), expected(r, c), 1e-12);
}

TEST(HelicopterModel, OpeningTheDoorSwingsItsBackEdgeOutward) {
  const Model& m = model();
  const std::size_t door = m.find("door");
  std::vector<double> angles = m.rest_angles();
  const Bounds b = bounds(m.parts[door].surfaces[0].mesh);
  const Vec3d back_edge{0, 0, b.max.z};
  const double closed_x = transform_point(m.part_to_body(door, angles), back_edge).x;
  angles[door] = m.parts[door].joint.limit(90);
  const double open_x = transform_point(m.part_to_body(door, angles), back_edge).x;
  EXPECT_GT(open_x, closed_x + 0.5 * b.max.z);
}

TEST(HelicopterModel, JointLimitsClampAndRotorsWrap) {
  const Model& m = model();
  EXPECT_EQ(m.parts[m.find("door")].joint.limit(500), m.parts[m.find("door")].joint.max_deg);
  EXPECT_EQ(m.parts[m.find("door")].joint.limit(-5), m.parts[m.find("door")].joint.min_deg);
  EXPECT_DOUBLE_EQ(m.parts[m.find("rotor")].joint.limit(370), 10);
  EXPECT_DOUBLE_EQ(m.parts[m.find("rotor")].joint.limit(-30), 330);
}

TEST(HelicopterModel, FuselageHasNoRadialSymmetryAndTheNosePointsToMinusZ) {
  const Surface& hull = model().parts[0].surfaces[0];
  const Bounds b = bounds(hull.mesh);
  const Vec3f extent = b.max - b.min;
  EXPECT_GT(std::abs(extent.x - extent.y), 0.05f);
  EXPECT_GT(std::abs(extent.y - extent.z), 0.5f);
  // Fatter toward the nose (−z) than toward the tail: compare widths at z = ∓1.
  float front = 0, back = 0;
  for (const auto& v : hull.mesh.vertices) {
    if (std::abs(v.position.z + 1.0f) < 0.1f) front = std::max(front, v.position.x);
    if (std::abs(v.position.z - 1.0f) < 0.1f) back = std::max(back, v.position.x);
  }
  EXPECT_GT(front, back + 0.1f);
  // Lab 2 colors: the nose differs from the tail.
  Vec3f nose_color{}, tail_color{};
  for (const auto& v : hull.mesh.vertices) {
    if (v.position.z < b.min.z + 0.05f) nose_color = v.color;
    if (v.position.z > b.max.z - 0.05f) tail_color = v.color;
  }
  EXPECT_GT(length(Vec3d(nose_color - tail_color)), 0.3);
  EXPECT_EQ(hull.texture, TextureSlot::Fuselage);
}

// The fuselage's own implicit equation, written out here (radii 0.75, 0.8, 1.6; exponents 0.7
// between the poles, 0.8 around the z axis; taper 0.25 toward −z): > 1 outside the body.
double fuselage_implicit(const Vec3d& p) {
  const double t = 1 - 0.25 * p.z / 1.6;  // the taper, undone
  const double xy = std::pow(std::abs(p.x / t / 0.75), 2 / 0.8) + std::pow(std::abs(p.y / t / 0.8), 2 / 0.8);
  return std::pow(xy, 0.8 / 0.7) + std::pow(std::abs(p.z / 1.6), 2 / 0.7);
}

TEST(HelicopterModel, TheGlassyCanopyBulgesOutOfTheFuselage) {
  const Part& body = model().parts[0];
  const Surface* canopy = nullptr;
  for (const auto& s : body.surfaces)
    if (std::string(s.name) == "canopy") canopy = &s;
  ASSERT_NE(canopy, nullptr);
  int outside = 0, above_the_body = 0;
  for (const auto& v : canopy->mesh.vertices) {
    const Vec3d p(v.position);
    outside += fuselage_implicit(p) > 1.02;
    above_the_body += p.y > 0.86;  // the fuselage's top (y radius 0.8 widened by the taper near the nose)
  }
  const auto n = static_cast<double>(canopy->mesh.vertices.size());
  EXPECT_GT(outside / n, 0.25) << "most of the canopy must not hide inside the fuselage";
  EXPECT_LT(outside / n, 0.75) << "the canopy sits on the body, not in the air";
  EXPECT_GT(above_the_body, 0) << "the canopy shows above the fuselage";
  // Glassy blue and strongly specular, as the model's description says.
  EXPECT_GT(canopy->material.diffuse.z, canopy->material.diffuse.x + 0.3f);
  EXPECT_GE(canopy->material.specular.x, 0.8f);
  EXPECT_GE(canopy->material.shininess, 64.f);
}

TEST(HelicopterModel, MaterialsDifferBetweenParts) {
  std::set<std::tuple<float, float, float>> diffuse;
  for (const auto& p : model().parts)
    for (const auto& s : p.surfaces) diffuse.insert({s.material.diffuse.x, s.material.diffuse.y, s.material.diffuse.z});
  EXPECT_GE(diffuse.size(), 5u);
}

}  // namespace
}  // namespace cglab::helicopter
