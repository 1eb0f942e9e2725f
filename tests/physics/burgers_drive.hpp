#pragma once
// Drives BurgersLaw alone, as a function of a prescribed history (no engine): the contact is two
// particles with normal +z; overlap and tangential velocity are set step by step. Force control
// uses that one step of the law is affine in the increment (eq. 2.37): two trial evaluations on
// copies of the history give the increment that yields the target force exactly.

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "hmadem/contact/burgers_law.hpp"

namespace hmadem::test {

inline const Vec3 kNormal(0.0, 0.0, 1.0);
inline const Vec3 kTangent(1.0, 0.0, 0.0);

struct BurgersDrive {
  BurgersLaw law;
  double dt;
  double sumRadii = 2.0;  // R = 1, as fig. 2.7
  ContactHistory history{};
  ContactGeometry geometry{kNormal, 0.0, Vec3::Zero(), 2.0, 0.5, 1.0};
  double shearDisplacement = 0.0;  // accumulated along kTangent (m)

  BurgersDrive(const BurgersLaw& l, double step, double radii) : law(l), dt(step), sumRadii(radii) {
    geometry.sumRadii = radii;
  }

  // One step at the prescribed overlap and tangential displacement increment along kTangent.
  ContactForce step(double overlap, double shearIncrement = 0.0) {
    geometry.overlap = overlap;
    geometry.relativeVelocity = kTangent * (shearIncrement / dt);
    shearDisplacement += shearIncrement;
    return law.force(geometry, history, dt);
  }

  // One step at which the normal force is `target` (> 0); returns the overlap it took.
  double stepToNormalForce(double target, double shearIncrement = 0.0) {
    if (history.active == 0) {  // eq. 2.40: f0 = K_m u0
      step(target / law.normalElement(sumRadii).maxwellStiffness, shearIncrement);
      return geometry.overlap;
    }
    const double u = geometry.overlap;
    const double probe = 1e-3 * u;
    const double f0 = trialNormal(u, shearIncrement);
    const double f1 = trialNormal(u + probe, shearIncrement);
    step(u + probe * (target - f0) / (f1 - f0), shearIncrement);
    return geometry.overlap;
  }

  // One step at which the tangential force on particle i is −target·kTangent (the element is
  // stretched along +kTangent) and the normal force is `normalTarget`. Returns the tangential
  // displacement reached.
  double stepToShearForce(double target, double normalTarget) {
    const double u = geometry.overlap;
    const double probeN = 1e-3 * u;
    const double probeS = 1e-3 * u;
    // The normal update does not depend on the shear increment: solve it first.
    const double fn0 = trialNormal(u, 0.0), fn1 = trialNormal(u + probeN, 0.0);
    const double un = u + probeN * (normalTarget - fn0) / (fn1 - fn0);
    const double s0 = -trial(un, 0.0).tangential.dot(kTangent);
    const double s1 = -trial(un, probeS).tangential.dot(kTangent);
    step(un, probeS * (target - s0) / (s1 - s0));
    return shearDisplacement;
  }

 private:
  ContactForce trial(double overlap, double shearIncrement) const {
    ContactHistory h = history;
    ContactGeometry g = geometry;
    g.overlap = overlap;
    g.relativeVelocity = kTangent * (shearIncrement / dt);
    return law.force(g, h, dt);
  }
  double trialNormal(double overlap, double shearIncrement) const {
    return trial(overlap, shearIncrement).normal;
  }
};

// Least-squares fit y ≈ c0 + c1 t + a sin ωt + b cos ωt (steady state with creep drift removed,
// as a dynamic modulus test reads it). Returns amplitude and the lag δ of y behind sin ωt.
struct SineFit {
  double amplitude;
  double lag;  // rad, y = … + amplitude·sin(ωt − lag)
};
inline SineFit fitSine(const std::vector<double>& t, const std::vector<double>& y, double omega) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(t.size()), 4);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const double ti = t[static_cast<std::size_t>(i)];
    a.row(i) << 1.0, ti - t.front(), std::sin(omega * ti), std::cos(omega * ti);
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
  // a sin − |b| cos: y = U cos δ sin ωt − U sin δ cos ωt.
  return {std::hypot(c(2), c(3)), std::atan2(-c(3), c(2))};
}

}  // namespace hmadem::test
