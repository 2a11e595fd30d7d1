// See follow_camera.h.
#include "flight/follow_camera.h"

#include <algorithm>
#include <cmath>

namespace cglab::flight {

void CameraState::clamp() {
  elevation_deg = std::clamp(elevation_deg, kMinElevation, kMaxElevation);
  distance = std::clamp(distance, kMinDistance, kMaxDistance);
  azimuth_deg = std::fmod(azimuth_deg, 360.0);
}

Mat4d camera_offset(const CameraState& c) {
  return rotation_y(radians(c.azimuth_deg)) * rotation_x(radians(-c.elevation_deg)) *
         translation(Vec3d{0, 0, c.distance});
}

Mat4d camera_frame(const CameraState& c, const Mat4d& followed_pose) {
  return c.chase ? followed_pose : translation(followed_pose.translation());
}

Mat4d view_matrix(const CameraState& c, const Mat4d& followed_pose) {
  return rigid_inverse(camera_frame(c, followed_pose) * camera_offset(c));
}

CameraReadings camera_readings(const CameraState& camera, const Mat4d& followed_pose) {
  CameraReadings r;
  r.Rd = rotation_y(radians(camera.azimuth_deg));
  r.Re = rotation_x(radians(-camera.elevation_deg));
  r.Td = translation(Vec3d{0, 0, camera.distance});
  r.C = camera_offset(camera);
  const auto reading = [&](bool chase) {
    CameraState c = camera;
    c.chase = chase;
    CameraReadings::Reading out;
    out.T = camera_frame(c, followed_pose);
    out.TC = out.T * r.C;
    out.view = view_matrix(c, followed_pose);
    out.eye = out.TC.translation();
    return out;
  };
  r.translate_only = reading(false);
  r.chase = reading(true);
  return r;
}

Frustum perspective(double fovy_deg, double aspect, double near, double far) {
  const double top = near * std::tan(radians(fovy_deg) / 2);
  const double right = top * aspect;
  return {-right, right, -top, top, near, far};
}

}  // namespace cglab::flight
