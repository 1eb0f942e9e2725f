#pragma once
// Rigid placement of a wall: the map from the wall's own frame (where its shape is simple, e.g. a
// plate in z = 0) to the world. Rotation by unit quaternion, as for the particles (DESIGN.md
// "Numbers"), so that a wall driven for 1e6 steps stays a rigid motion after renormalisation.

#include "hmadem/core/types.hpp"

namespace hmadem {

struct Pose {
  Vec3 position = Vec3::Zero();         // world position of the local origin (m)
  Quat orientation = Quat::Identity();  // local → world rotation, unit

  Vec3 toLocal(const Vec3& world) const { return orientation.conjugate() * (world - position); }
  Vec3 toWorld(const Vec3& local) const { return orientation * local + position; }
  Vec3 directionToWorld(const Vec3& localDir) const { return orientation * localDir; }
  Vec3 directionToLocal(const Vec3& worldDir) const { return orientation.conjugate() * worldDir; }
};

// The rotation that takes the local +z axis onto `normal` (any length > 0) and, where given, the
// local +x axis onto the part of `xAxis` perpendicular to `normal`. Without xAxis the shortest
// rotation is used, which is ambiguous for normal = −z; factories that care pass xAxis.
inline Quat orientationFromNormal(const Vec3& normal) {
  return Quat::FromTwoVectors(Vec3::UnitZ(), normal.normalized());
}

inline Quat orientationFromNormal(const Vec3& normal, const Vec3& xAxis) {
  const Vec3 z = normal.normalized();
  Vec3 x = xAxis - xAxis.dot(z) * z;
  if (x.squaredNorm() < 1e-24 * xAxis.squaredNorm() || x.squaredNorm() == 0.0) {
    return orientationFromNormal(normal);  // xAxis parallel to the normal: no in-plane choice
  }
  x.normalize();
  Mat3 frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return Quat(frame).normalized();
}

}  // namespace hmadem
