// See helicopter_model.h: the geometry and hierarchy of the helicopter.
#include "helicopter/helicopter_model.h"

#include <algorithm>
#include <cmath>

#include "geometry/surfaces.h"

namespace cglab::helicopter {

namespace {

using namespace geometry;  // the model is made of geometry/ meshes and surfaces throughout

constexpr Vec3f kRed{0.80f, 0.12f, 0.08f};
constexpr Vec3f kNoseYellow{0.95f, 0.80f, 0.10f};
constexpr Vec3f kBelly{0.85f, 0.85f, 0.80f};
constexpr Vec3f kGlass{0.25f, 0.45f, 0.85f};
constexpr Vec3f kMetal{0.35f, 0.36f, 0.40f};
constexpr Vec3f kDark{0.15f, 0.15f, 0.17f};
constexpr Vec3f kDoor{0.95f, 0.50f, 0.10f};
constexpr Vec3f kWhite{0.92f, 0.92f, 0.92f};

Mat4d rotated_then_moved(const Mat4d& rotation, const Vec3d& position) { return translation(position) * rotation; }

// Colors that make orientation unmistakable without lighting (Lab 2): yellow nose, red top,
// light belly, blended smoothly by position.
Mesh painted_fuselage(Mesh mesh, double half_length) {
  for (auto& v : mesh.vertices) {
    const double nose = std::clamp((-v.position.z / half_length - 0.45) / 0.4, 0.0, 1.0);
    const double belly = std::clamp(-v.position.y / 0.5, 0.0, 1.0);
    const Vec3f body = lerp(kRed, kBelly, static_cast<float>(belly));
    v.color = lerp(body, kNoseYellow, static_cast<float>(nose));
  }
  return mesh;
}

Surface surface(const char* name, Mesh mesh, Vec3f color, float specular, float shininess,
                TextureSlot texture = TextureSlot::None) {
  return {name, colored(std::move(mesh), color), make_material(color, specular, shininess), texture};
}

// The textured (livery) surfaces are near-white so the texture and a per-helicopter tint
// (ModelDrawStyle::tint, labs/model_drawing.h) give their color under GL_MODULATE.
Material livery() { return make_material({0.95f, 0.95f, 0.95f}, 0.7f, 24.f); }

Part make_body() {
  Part body;
  body.name = "body";
  const SuperellipsoidShape fuselage{{0.75, 0.8, 1.6}, 0.7, 0.8, 0.25};
  Surface hull{"fuselage", painted_fuselage(superellipsoid(fuselage, 36, 24), fuselage.radii.z), livery(),
               TextureSlot::Fuselage};
  body.surfaces.push_back(std::move(hull));

  // The canopy bulges out of the upper front of the fuselage (about a third of it outside, the
  // rest sunk into the body so it sits on it): the glassy blue bubble is seen from every side.
  body.surfaces.push_back(surface(
      "canopy", transformed(sphere(1.0, 24, 14), translation(Vec3d{0, 0.5, -1.1}) * scale(Vec3d{0.6, 0.5, 0.75})),
      kGlass, 0.9f, 90.f));
  const SuperellipsoidShape boom{{0.17, 0.2, 1.4}, 1.0, 1.0, 0.45};
  Mesh tail = colored(transformed(superellipsoid(boom, 24, 16), translation(Vec3d{0, 0.25, 2.3})), kRed);
  body.surfaces.push_back({"tail_boom", std::move(tail), livery(), TextureSlot::Fuselage});

  Mesh fins = transformed(box({0.06, 0.8, 0.5}), translation(Vec3d{0, 0.7, 3.5}));
  append(fins, transformed(box({0.9, 0.05, 0.3}), translation(Vec3d{0, 0.3, 3.25})));
  body.surfaces.push_back(surface("fins", std::move(fins), kWhite, 0.3f, 20.f));

  Mesh gear;
  for (const double side : {-1.0, 1.0}) {
    append(gear,
           transformed(cylinder(0.05, 2.6, 12), rotated_then_moved(rotation_x(pi / 2), {side * 0.62, -1.05, -1.4})));
    for (const double z : {-0.7, 0.7})
      append(gear, transformed(box({0.06, 0.4, 0.06}), translation(Vec3d{side * 0.55, -0.85, z})));
  }
  body.surfaces.push_back(surface("skids", std::move(gear), kDark, 0.7f, 60.f));
  return body;
}

Part make_door() {
  Part door;
  door.name = "door";
  door.parent = 0;
  door.attachment = translation(Vec3d{0.80, 0.0, -0.45});  // hinge line at the door's front edge
  door.joint = {{0, 1, 0}, 0, 100, false, 0};              // opens outward (positive angle swings +x)
  door.surfaces.push_back(
      surface("door", transformed(box({0.05, 0.6, 0.75}), translation(Vec3d{0.025, 0.02, 0.375})), kDoor, 0.4f, 30.f));
  return door;
}

Part make_mast() {
  Part mast;
  mast.name = "mast";
  mast.parent = 0;
  mast.attachment = translation(Vec3d{0, 0.76, 0.1});  // on the roof, behind the canopy
  mast.joint = {{1, 0, 0}, -15, 15, false, 0};         // tilts the rotor plane forward/back
  mast.surfaces.push_back(surface("mast", cylinder(0.07, 0.4, 16), kMetal, 0.8f, 70.f));
  return mast;
}

Part make_rotor(int mast_index) {
  Part rotor;
  rotor.name = "rotor";
  rotor.parent = mast_index;
  rotor.attachment = translation(Vec3d{0, 0.4, 0});  // top of the mast
  rotor.joint = {{0, 1, 0}, 0, 0, true, 0};
  rotor.surfaces.push_back(surface("hub", superellipsoid({{0.17, 0.17, 0.09}, 1, 1, 0}, 20, 12), kMetal, 0.8f, 70.f));
  // superellipsoid's polar axis is z: turn the flattened hub so it is flat in the rotor plane.
  rotor.surfaces.back().mesh = transformed(rotor.surfaces.back().mesh, rotation_x(pi / 2));
  Mesh blades, tips;
  for (int k = 0; k < 4; ++k) {
    const Mat4d around = rotation_y(k * pi / 2);
    append(blades, transformed(box({2.4, 0.03, 0.2}), around * translation(Vec3d{1.3, 0, 0})));
    if (k == 0) append(tips, transformed(box({0.3, 0.035, 0.21}), around * translation(Vec3d{2.35, 0, 0})));
  }
  rotor.surfaces.push_back(surface("blades", std::move(blades), kDark, 0.5f, 40.f));
  rotor.surfaces.push_back(surface("blade_tip", std::move(tips), kNoseYellow, 0.5f, 40.f));
  return rotor;
}

Part make_tail_rotor() {
  Part rotor;
  rotor.name = "tail_rotor";
  rotor.parent = 0;
  rotor.attachment = translation(Vec3d{0.1, 0.75, 3.5});  // right side of the fin
  rotor.joint = {{1, 0, 0}, 0, 0, true, 0};
  rotor.surfaces.push_back(
      surface("tail_hub", transformed(cylinder(0.06, 0.08, 12), rotation_z(-pi / 2)), kMetal, 0.8f, 70.f));
  Mesh blades = transformed(box({0.02, 0.9, 0.1}), translation(Vec3d{0.05, 0, 0}));
  Mesh tip = transformed(box({0.025, 0.12, 0.11}), translation(Vec3d{0.05, 0.4, 0}));
  rotor.surfaces.push_back(surface("tail_blades", std::move(blades), kDark, 0.5f, 40.f));
  rotor.surfaces.push_back(surface("tail_tip", std::move(tip), kNoseYellow, 0.5f, 40.f));
  return rotor;
}

}  // namespace

double Joint::limit(double angle_deg) const {
  if (continuous) {
    const double wrapped = std::fmod(angle_deg, 360.0);
    return wrapped < 0 ? wrapped + 360.0 : wrapped;
  }
  return std::clamp(angle_deg, min_deg, max_deg);
}

std::size_t Model::find(std::string_view name_or_path) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name_or_path || (!parts[i].path.empty() && parts[i].path == name_or_path)) return i;
  return parts.size();
}

Mat4d Model::edge_transform(std::size_t part, double angle_deg) const {
  const Part& p = parts.at(part);
  if (!p.joint.movable()) return p.attachment;
  return p.attachment * rotation_axis_angle(p.joint.axis, radians(angle_deg));
}

Mat4d Model::part_to_body(std::size_t part, std::span<const double> angles_deg) const {
  Mat4d m = Mat4d::identity();
  for (int i = static_cast<int>(part); i > 0; i = parts[static_cast<std::size_t>(i)].parent)
    m = edge_transform(static_cast<std::size_t>(i), angles_deg[static_cast<std::size_t>(i)]) * m;
  return m;
}

std::vector<double> Model::rest_angles() const {
  std::vector<double> angles;
  for (const auto& p : parts) angles.push_back(p.joint.rest_deg);
  return angles;
}

std::size_t Model::triangle_count() const {
  std::size_t n = 0;
  for (const auto& p : parts)
    for (const auto& s : p.surfaces) n += s.mesh.triangle_count();
  return n;
}

Model make_helicopter_model() {
  Model model;
  model.parts.push_back(make_body());
  model.parts.push_back(make_door());
  model.parts.push_back(make_mast());
  model.parts.push_back(make_rotor(2));
  model.parts.push_back(make_tail_rotor());
  for (auto& p : model.parts)
    if (p.parent >= 0) {
      const std::string& parent_path = model.parts[static_cast<std::size_t>(p.parent)].path;
      p.path = parent_path.empty() ? p.name : parent_path + "/" + p.name;
    }
  return model;
}

}  // namespace cglab::helicopter
