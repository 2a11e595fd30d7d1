// Lab 2 (Assignment 2): four helicopters turned by the same ±X/±Y/±Z inputs through four rotation
// representations — Euler angles, local-axis matrix, world-axis matrix, quaternion — drawn with
// legacy GL exactly as each scheme's call list says (rotations/), under an orbiting view. The
// panel shows every stored state live, the GL calls that built each transform, drift, and a
// gimbal-lock demonstration; a right-click menu offers the six rotations.
#pragma once

#include <array>
#include <memory>

#include "core/math/mat.h"
#include "labs/lab.h"
#include "rotations/helicopter_fleet.h"

namespace cglab {

namespace helicopter {
struct Model;
}
struct ModelHandle;

class RotationsLab final : public Lab {
 public:
  RotationsLab();
  ~RotationsLab() override;

  void setup() override;
  void teardown() override;
  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  std::string status() const override;

  // What the last draw() read back from GL (CONTRACTS.md, `rotations dump`): the modelview before
  // any helicopter's transform, and each helicopter's modelview just before its geometry.
  struct Readback {
    Mat4d view = Mat4d::identity();
    std::array<Mat4d, rotations::HelicopterFleet::kCount> modelviews{};
  };
  const Readback& readback() const { return readback_; }
  const rotations::HelicopterFleet& fleet() const { return fleet_; }
  // The camera transform the lab multiplies onto the identity modelview (look_at of the orbit).
  Mat4d view_matrix() const;

 private:
  void turn(const rotations::RotationInput& input);
  void demonstrate_gimbal_lock();
  void apply_random_inputs(int count);
  void draw_helicopter() const;
  void input_menu_items();
  void label_helicopters() const;

  rotations::HelicopterFleet fleet_;
  Readback readback_;
  Mat4d projection_ = Mat4d::identity();  // as read back in the last draw(), for the panel's labels
  std::unique_ptr<helicopter::Model> model_;
  std::unique_ptr<ModelHandle> model_handle_;
  std::vector<double> part_angles_;

  // Parameters (controls()).
  double azimuth_deg_ = 35, elevation_deg_ = 22, distance_ = 19.5;
  bool reorthonormalize_ = false;
  bool local_axes_ = true;

  // Mouse-drag orbit.
  bool dragging_ = false;
  double last_x_ = 0, last_y_ = 0;
  unsigned random_batches_ = 0;  // seeds successive random-input batches differently
};

std::unique_ptr<Lab> make_rotations_lab(const LabContext& context);

}  // namespace cglab
