// The follow camera of Assignment 3 Part I (docs/reference.md, "Flight"): the camera with respect to the
// followed helicopter is C = Rd·Re·Td — Rd about y by the azimuth, Re about x by −elevation (a
// positive elevation raises the camera), Td along z by the distance. It translates with the
// helicopter but does not turn with it: the frame it hangs from, T, is the helicopter's position
// only (unless `chase` is on, then T is the whole pose). Viewing matrix (the first thing on the
// modelview) = (T·C)⁻¹, so the followed body is drawn at C⁻¹·R (just C⁻¹ when chasing).
#pragma once

#include "core/math/mat.h"

namespace cglab::flight {

struct CameraState {
  int follows = 0;            // index of the followed helicopter
  double azimuth_deg = 35;    // about the world's (helicopter's, when chasing) y axis
  double elevation_deg = 18;  // kept within ±89°: the view never flips over the pole
  double distance = 13;       // kept within [kMinDistance, kMaxDistance]
  bool chase = false;         // also turn with the helicopter (T = whole pose)
  static constexpr double kMinElevation = -89, kMaxElevation = 89;
  static constexpr double kMinDistance = 2, kMaxDistance = 80;
  void clamp();
};

// C = Rd·Re·Td.
Mat4d camera_offset(const CameraState& camera);
// T: the frame the camera hangs from, given the followed helicopter's pose.
Mat4d camera_frame(const CameraState& camera, const Mat4d& followed_pose);
// (T·C)⁻¹ — the viewing transform.
Mat4d view_matrix(const CameraState& camera, const Mat4d& followed_pose);

// Both readings of the spec's follow camera, for the teaching view: C's three
// factors, and for each reading of T — the helicopter's position only (translate-only, the
// default) and its whole pose (chase, the implementation note's reading) — T, T·C, the viewing
// transform (T·C)⁻¹ and where the eye is in the world.
struct CameraReadings {
  Mat4d Rd, Re, Td, C;
  struct Reading {
    Mat4d T, TC, view;
    Vec3d eye;
  };
  Reading translate_only, chase;
};
CameraReadings camera_readings(const CameraState& camera, const Mat4d& followed_pose);

// glFrustum arguments for a vertical field of view and the window's aspect ratio (width/height).
struct Frustum {
  double left, right, bottom, top, near, far;
};
Frustum perspective(double fovy_deg, double aspect, double near, double far);

}  // namespace cglab::flight
