#pragma once
// A wall: a shape in its own frame, a pose that places it, the rigid velocity a driver gives it,
// and the contact force and torque the engine accumulates on it (STYLE.md habit 3: a wall answers
// geometry, a driver moves it, a law pushes on it).

#include <cmath>
#include <string>
#include <utility>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/pose.hpp"
#include "hmadem/geometry/wall_contact.hpp"
#include "hmadem/geometry/wall_shape.hpp"

namespace hmadem {

struct Wall {
  std::string name;
  WallShape shape;
  Pose pose;                            // local → world
  Vec3 velocity = Vec3::Zero();         // of pose.position (m/s)
  Vec3 angularVelocity = Vec3::Zero();  // world frame (rad/s)
  Vec3 force = Vec3::Zero();            // contact force on the wall, summed each step (N)
  Vec3 torque = Vec3::Zero();           // contact torque about pose.position (N·m)

  // World-frame contacts of a sphere: centre to local, the shape answers, answers back to world.
  template <class Emit>
  void forEachContact(const Vec3& centre, double radius, Emit&& emit) const {
    const Vec3 local = pose.toLocal(centre);
    std::visit(
        [&](const auto& s) {
          s.contacts(local, radius, [&](const WallContactPoint& c) {
            emit(WallContactPoint{pose.directionToWorld(c.normal), pose.toWorld(c.point), c.overlap,
                                  c.feature});
          });
        },
        shape);
  }

  // Rigid-body velocity of the wall material at a world point (for the relative contact velocity).
  Vec3 surfaceVelocity(const Vec3& worldPoint) const {
    return velocity + angularVelocity.cross(worldPoint - pose.position);
  }

  // Moves the pose over dt with the current velocities: translation of pose.position and an
  // exact rotation by |ω| dt about ω (world frame), renormalised so the pose stays rigid.
  void advance(double dt) {
    pose.position += velocity * dt;
    const double angle = angularVelocity.norm() * dt;
    if (angle > 0.0) {
      const Quat turn(Eigen::AngleAxisd(angle, angularVelocity.normalized()));
      pose.orientation = (turn * pose.orientation).normalized();
    }
  }

  void clearLoads() {
    force.setZero();
    torque.setZero();
  }
};

}  // namespace hmadem
