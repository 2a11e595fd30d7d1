// Independent reference for the rotation tests: the four helicopters' modeling matrices composed
// with Eigen straight from the assignment's wording, sharing no code with src/rotations/ or
// core/math (so an error in either shows up as a mismatch rather than being reproduced).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

namespace cglab::rotations::reference {

struct Step {
  int axis;     // 0 = X, 1 = Y, 2 = Z
  double sign;  // +1 counter-clockwise looking down the axis toward the origin, -1 the other way
};

inline Eigen::Vector3d unit_axis(int axis) { return Eigen::Vector3d::Unit(axis); }
inline Eigen::AngleAxisd turn(const Step& s) {
  return Eigen::AngleAxisd(s.sign * 15.0 * M_PI / 180.0, unit_axis(s.axis));
}

inline Eigen::Matrix4d placed(const Eigen::Vector3d& position, const Eigen::Matrix3d& r) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = position;
  return m;
}

// Helicopter 1: the sums of the inputs per axis as X-Y-Z Euler angles, R = Rx·Ry·Rz.
inline Eigen::Matrix3d euler(const std::vector<Step>& steps) {
  double angle[3] = {0, 0, 0};
  for (const auto& s : steps) angle[s.axis] += s.sign * 15.0 * M_PI / 180.0;
  return (Eigen::AngleAxisd(angle[0], unit_axis(0)) * Eigen::AngleAxisd(angle[1], unit_axis(1)) *
          Eigen::AngleAxisd(angle[2], unit_axis(2)))
      .toRotationMatrix();
}
// Helicopters 2 (and 4): each turn about the current local axes — R1·R2·…·Rn.
inline Eigen::Matrix3d local(const std::vector<Step>& steps) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (const auto& s : steps) r = r * turn(s).toRotationMatrix();
  return r;
}
// Helicopter 3: each turn about the world axes — Rn·…·R2·R1.
inline Eigen::Matrix3d world(const std::vector<Step>& steps) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (const auto& s : steps) r = turn(s).toRotationMatrix() * r;
  return r;
}
// Helicopter 4 through Eigen's own quaternion product, q1·q2·…·qn.
inline Eigen::Matrix3d quaternion(const std::vector<Step>& steps) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (const auto& s : steps) q = q * Eigen::Quaterniond(turn(s));
  return q.toRotationMatrix();
}

inline std::string name(const Step& s) { return std::string(s.sign > 0 ? "+" : "-") + "XYZ"[s.axis]; }
inline std::string names(const std::vector<Step>& steps) {
  std::string out;
  for (const auto& s : steps) out += (out.empty() ? "" : " ") + name(s);
  return out;
}

// A reproducible random sequence (a small LCG here, not core/rng, to stay independent).
inline std::vector<Step> random_steps(unsigned seed, int count) {
  std::vector<Step> steps;
  unsigned long long state = seed * 6364136223846793005ull + 1442695040888963407ull;
  for (int i = 0; i < count; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const unsigned pick = static_cast<unsigned>(state >> 33) % 6u;
    steps.push_back({static_cast<int>(pick / 2), pick % 2 == 0 ? 1.0 : -1.0});
  }
  return steps;
}

}  // namespace cglab::rotations::reference
