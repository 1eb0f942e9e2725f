#pragma once
// GyratoryMotion: the kinematics of the Superpave gyratory compactor (chapter 4 of the founding
// document; AASHTO T 312). Two variants, so that they can be compared:
//
// - Real (the machine): the end platens stay horizontal and parallel; the mold's axis is tilted by
//   the internal angle θ and the direction of the tilt precesses at the gyration speed,
//     R(t) = R_z(ψ) · R_x(θ) · R_z(−ψ),  ψ = 2π f t,
//   i.e. at every instant a rotation by θ about the horizontal axis R_z(ψ)·x̂. Such a rotation has
//   no twist about the vertical (its swing–twist decomposition is a pure swing), and R returns to
//   the start after each gyration: the mold wobbles but never spins relative to the specimen.
// - Seed (the document's YADE model, appendices B and C): the mold stays vertical and only the top
//   plate is tilted by θ and turned about the vertical axis at the gyration speed; the plate
//   spins, dragging the top of the specimen round by friction.
//
// Both drivers set the wall's pose at the step's start exactly and give it the rigid velocity
// that carries it to the exact pose one step later, so the contact law sees the true surface
// velocity. The tilt grows smoothly from 0 over the first `rampGyrations` (a real compactor also
// tilts the loaded mold gradually; a sudden tilt would drive the mold into the particles).

#include <cstddef>

#include "hmadem/engine/scene.hpp"

namespace hmadem::control {

enum class GyrationKinematics { Real, Seed };

struct GyratoryMotionParameters {
  double angle_deg = 1.25;      // tilt: 1.25° external as in the document; 1.16° internal today
  double speed_rpm = 30.0;      // gyrations per minute (AASHTO T 312: 30)
  double rampGyrations = 0.25;  // the tilt grows from 0 to angle_deg over this many gyrations
  GyrationKinematics kinematics = GyrationKinematics::Real;
  double frequency_Hz() const;
  double period_s() const { return 1.0 / frequency_Hz(); }
};

// Tilt θ(t) (rad) after `elapsed` seconds of gyration: a smoothstep ramp, then constant.
double tiltAngle(const GyratoryMotionParameters& parameters, double elapsed_s);
// Precession angle ψ = 2π f t (rad).
double precessionAngle(const GyratoryMotionParameters& parameters, double elapsed_s);
// R_z(ψ) · R_x(θ) · R_z(−ψ): the rotation by θ about the horizontal axis at azimuth ψ.
Quat gyratoryTilt(double theta_rad, double psi_rad);
// Twist of q about the unit `axis` (swing–twist decomposition), in (−π, π].
double twistAngle(const Quat& q, const Vec3& axis);
// The rigid angular velocity that turns `from` into `to` in dt (world frame).
Vec3 angularVelocityBetween(const Quat& from, const Quat& to, double dt);

// Real kinematics: tilts the mold wall about `pivot` (the specimen's centre on the axis).
class MoldGyration {
 public:
  MoldGyration(std::size_t wall, Pose start, Vec3 pivot, GyratoryMotionParameters parameters,
               double startTime_s);
  Pose poseAt(double time_s) const;
  void operator()(Scene& scene) const;

 private:
  std::size_t wall_;
  Pose start_;
  Vec3 pivot_;
  GyratoryMotionParameters parameters_;
  double startTime_s_;
};

// The document's variant: tilts the top plate by θ about world x, then turns it about the
// vertical through its pose.position at the gyration speed (its position is left to the servo).
class SeedPlateGyration {
 public:
  SeedPlateGyration(std::size_t wall, Quat startOrientation, GyratoryMotionParameters parameters,
                    double startTime_s);
  Quat orientationAt(double time_s) const;
  void operator()(Scene& scene) const;

 private:
  std::size_t wall_;
  Quat start_;
  GyratoryMotionParameters parameters_;
  double startTime_s_;
};

}  // namespace hmadem::control
