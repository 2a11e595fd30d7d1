// Assignment 3's exercise on both sides of the child process (docs/exercises.md): the packed
// arguments of follow_camera, and where a student's C, T or ground-shadow matrix departs from
// flight/follow_camera.h and flight/light_and_ground.h (the shadow by where it sends points: a
// projection is defined up to a factor). The grader reports it (grade_flight.cpp, where these are
// defined); the flight lab names the departing matrix.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/math/mat.h"
#include "flight/follow_camera.h"

namespace cglab::exercise {

std::vector<double> follow_camera_arguments(const flight::CameraState& camera, const Mat4d& pose);

struct CameraDeparture {
  std::string matrix;   // "C" or "T"
  std::string message;  // "C = Rd Re Td (azimuth …): row 0, column 2 is …"
};
// `out` is the student's C then T (32 values); pose_text describes the pose for the message.
std::optional<CameraDeparture> follow_camera_departure(const flight::CameraState& camera, const Mat4d& pose,
                                                       const std::vector<double>& out, const std::string& pose_text);
std::optional<std::string> shadow_departure(const Vec3d& light, double ground_y, const Mat4d& got);

}  // namespace cglab::exercise
