#include "hmadem/control/gyratory_motion.hpp"

#include <algorithm>
#include <cmath>

#include "hmadem/core/units.hpp"

namespace hmadem::control {

double GyratoryMotionParameters::frequency_Hz() const {
  return speed_rpm * units::rpm;
}

double tiltAngle(const GyratoryMotionParameters& parameters, double elapsed_s) {
  const double theta = parameters.angle_deg * units::deg;
  const double ramp_s = parameters.rampGyrations * parameters.period_s();
  if (ramp_s <= 0.0 || elapsed_s >= ramp_s) return theta;
  const double s = std::max(0.0, elapsed_s / ramp_s);
  return theta * s * s * (3.0 - 2.0 * s);  // smoothstep: zero rate at both ends
}

double precessionAngle(const GyratoryMotionParameters& parameters, double elapsed_s) {
  return 2.0 * kPi * parameters.frequency_Hz() * elapsed_s;
}

Quat gyratoryTilt(double theta_rad, double psi_rad) {
  const Vec3 axis(std::cos(psi_rad), std::sin(psi_rad), 0.0);  // R_z(ψ)·x̂
  return Quat(Eigen::AngleAxisd(theta_rad, axis));
}

double twistAngle(const Quat& q, const Vec3& axis) {
  const double along = q.vec().dot(axis);
  double angle = 2.0 * std::atan2(along, q.w());
  if (angle > kPi) angle -= 2.0 * kPi;
  if (angle <= -kPi) angle += 2.0 * kPi;
  return angle;
}

Vec3 angularVelocityBetween(const Quat& from, const Quat& to, double dt) {
  Quat turn = to * from.conjugate();
  if (turn.w() < 0.0) turn.coeffs() *= -1.0;  // the short way round
  const Eigen::AngleAxisd aa(turn.normalized());
  return aa.axis() * (aa.angle() / dt);
}

MoldGyration::MoldGyration(std::size_t wall, Pose start, Vec3 pivot,
                           GyratoryMotionParameters parameters, double startTime_s)
    : wall_(wall),
      start_(start),
      pivot_(pivot),
      parameters_(parameters),
      startTime_s_(startTime_s) {}

Pose MoldGyration::poseAt(double time_s) const {
  const double elapsed = time_s - startTime_s_;
  const Quat tilt =
      gyratoryTilt(tiltAngle(parameters_, elapsed), precessionAngle(parameters_, elapsed));
  Pose pose;
  pose.position = pivot_ + tilt * (start_.position - pivot_);
  pose.orientation = (tilt * start_.orientation).normalized();
  return pose;
}

void MoldGyration::operator()(Scene& scene) const {
  Wall& wall = scene.walls[wall_];
  const Pose now = poseAt(scene.time);
  const Pose next = poseAt(scene.time + scene.dt);
  wall.pose = now;
  wall.velocity = (next.position - now.position) / scene.dt;
  wall.angularVelocity = angularVelocityBetween(now.orientation, next.orientation, scene.dt);
}

SeedPlateGyration::SeedPlateGyration(std::size_t wall, Quat startOrientation,
                                     GyratoryMotionParameters parameters, double startTime_s)
    : wall_(wall), start_(startOrientation), parameters_(parameters), startTime_s_(startTime_s) {}

Quat SeedPlateGyration::orientationAt(double time_s) const {
  const double elapsed = time_s - startTime_s_;
  const Quat tilt(Eigen::AngleAxisd(tiltAngle(parameters_, elapsed), Vec3::UnitX()));
  const Quat turn(Eigen::AngleAxisd(precessionAngle(parameters_, elapsed), Vec3::UnitZ()));
  return (turn * tilt * start_).normalized();
}

void SeedPlateGyration::operator()(Scene& scene) const {
  Wall& wall = scene.walls[wall_];
  const Quat now = orientationAt(scene.time);
  wall.pose.orientation = now;
  wall.angularVelocity =
      angularVelocityBetween(now, orientationAt(scene.time + scene.dt), scene.dt);
}

}  // namespace hmadem::control
