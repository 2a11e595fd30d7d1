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
  return rotation_y(radians(c.azimuth_deg)) * rotation_x(radians(-c.elevation_deg)) * translation(Vec3d{0, 0, c.distance});
}

Mat4d camera_frame(const CameraState& c, const Mat4d& followed_pose) {
  return c.chase ? followed_pose : translation(followed_pose.translation());
}

Mat4d view_matrix(const CameraState& c, const Mat4d& followed_pose) {
  return rigid_inverse(camera_frame(c, followed_pose) * camera_offset(c));
}

Frustum perspective(double fovy_deg, double aspect, double near, double far) {
  const double top = near * std::tan(radians(fovy_deg) / 2);
  const double right = top * aspect;
  return {-right, right, -top, top, near, far};
}

}  // namespace cglab::flight
