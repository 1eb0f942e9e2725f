#include "hmadem/contact/burgers_law.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/core/units.hpp"

namespace hmadem {
namespace {

void requirePositive(double value, const char* key) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError({"", key, std::nullopt, "> 0"},
                     "Burgers parameter is " + std::to_string(value));
}

// Coefficients of eq. 2.28/2.37 for one element and one step. The compliances are given per
// unit of scale; `invScale` = 1/D turns them into the contact's.
struct CenteredStep {
  double kelvinDecay;  // B/A
  double kelvinGain;   // Δt/(2 C_k A)
  double kelvinLoad;   // 1 − B/A
  double invC;         // 1/C
  double dOverC;       // D/C
};

CenteredStep centeredStep(double dt, double kelvinRate, double invKm, double invTwoCm,
                          double invTwoCk, double invScale) {
  const double r = 0.5 * dt * kelvinRate;  // K_k Δt / (2 C_k)
  const double invA = 1.0 / (1.0 + r);
  const double gain = dt * invTwoCk * invScale * invA;
  const double maxwell = dt * invTwoCm * invScale;
  const double spring = invKm * invScale;
  const double c = gain + spring + maxwell;
  const double d = gain - spring + maxwell;
  const double invC = 1.0 / c;
  return {(1.0 - r) * invA, gain, 2.0 * r * invA, invC, d * invC};
}

}  // namespace

BurgersLaw::BurgersLaw(const BurgersLawParameters& p) : parameters_(p) {
  double km, cm, kk, ck;  // per unit of scale (SI)
  if (p.scaleWithRadii) {
    requirePositive(p.E1_MPa, "E1_MPa");
    requirePositive(p.eta1_MPa_s, "eta1_MPa_s");
    requirePositive(p.E2_MPa, "E2_MPa");
    requirePositive(p.eta2_MPa_s, "eta2_MPa_s");
    // Pa·m = N/m and Pa·s·m = N·s/m once multiplied by D (appendix A2).
    km = p.E1_MPa * units::MPa;
    cm = p.eta1_MPa_s * units::MPa;
    kk = p.E2_MPa * units::MPa;
    ck = p.eta2_MPa_s * units::MPa;
  } else {
    requirePositive(p.Km_N_per_m, "Km_N_per_m");
    requirePositive(p.Cm_N_s_per_m, "Cm_N_s_per_m");
    requirePositive(p.Kk_N_per_m, "Kk_N_per_m");
    requirePositive(p.Ck_N_s_per_m, "Ck_N_s_per_m");
    km = p.Km_N_per_m;
    cm = p.Cm_N_s_per_m;
    kk = p.Kk_N_per_m;
    ck = p.Ck_N_s_per_m;
  }
  if (!(p.poisson > -1.0 && p.poisson < 0.5))
    throw InputError({"", "poisson", std::nullopt, "-1 < ν < 0.5"},
                     "Poisson ratio is " + std::to_string(p.poisson));
  if (!(p.friction_angle_deg >= 0.0 && p.friction_angle_deg < 90.0))
    throw InputError({"", "friction_angle_deg", std::nullopt, "0 <= φ < 90"},
                     "friction angle is " + std::to_string(p.friction_angle_deg));
  unit_ = {km, cm, kk, ck};
  kelvinRate_ = kk / ck;
  kmNormal_ = km;
  invKmNormal_ = 1.0 / km;
  invTwoCmNormal_ = 0.5 / cm;
  invTwoCkNormal_ = 0.5 / ck;
  shearFactor_ = 2.0 * (1.0 + p.poisson);
  friction_ = std::tan(p.friction_angle_deg * units::deg);
}

BurgersElement BurgersLaw::normalElement(double sumRadii) const {
  const double s = parameters_.scaleWithRadii ? sumRadii : 1.0;
  return {unit_.maxwellStiffness * s, unit_.maxwellViscosity * s, unit_.kelvinStiffness * s,
          unit_.kelvinViscosity * s};
}

BurgersElement BurgersLaw::shearElement(double sumRadii) const {
  BurgersElement e = normalElement(sumRadii);
  e.maxwellStiffness /= shearFactor_;
  e.maxwellViscosity /= shearFactor_;
  e.kelvinStiffness /= shearFactor_;
  e.kelvinViscosity /= shearFactor_;
  return e;
}

ContactForce BurgersLaw::force(const ContactGeometry& g, ContactHistory& h, double dt) const {
  if (!(g.overlap > 0.0)) {
    h = ContactHistory{};
    return {};
  }
  const double scale = parameters_.scaleWithRadii ? g.sumRadii : 1.0;
  if (h.active == 0) {  // eq. 2.38–2.40: all of the first overlap is in the Maxwell spring
    h = ContactHistory{};
    h.active = 1;
    h.overlap = g.overlap;
    h.normalForce = kmNormal_ * scale * g.overlap;
    return {h.normalForce, Vec3::Zero()};
  }
  const double invScale = 1.0 / scale;
  h.flags = 0;

  // Normal direction, driven by the signed change of overlap (eq. 2.36–2.37).
  const CenteredStep sn =
      centeredStep(dt, kelvinRate_, invKmNormal_, invTwoCmNormal_, invTwoCkNormal_, invScale);
  const double du = g.overlap - h.overlap;
  double fn = (du + sn.kelvinLoad * h.normalKelvin) * sn.invC - sn.dOverC * h.normalForce;
  if (fn < 0.0 && !parameters_.allowTension) {
    fn = 0.0;  // no tension: the element carries zero force, the Kelvin part recovers freely
    h.flags |= kTensionCut;
  }
  h.normalKelvin = sn.kelvinDecay * h.normalKelvin + sn.kelvinGain * (fn + h.normalForce);
  h.normalForce = fn;
  h.overlap = g.overlap;

  // Shear direction: same element with compliances 2(1 + ν) times larger, per component of the
  // tangential displacement increment; the carried state follows the contact frame.
  const Vec3& n = g.normal;
  rotateIntoTangentPlane(h.shearForce, n);
  rotateIntoTangentPlane(h.shearKelvin, n);
  const Vec3 dus = (g.relativeVelocity - g.relativeVelocity.dot(n) * n) * dt;
  const CenteredStep ss =
      centeredStep(dt, kelvinRate_, invKmNormal_ * shearFactor_, invTwoCmNormal_ * shearFactor_,
                   invTwoCkNormal_ * shearFactor_, invScale);
  const Vec3 s0 = -h.shearForce;  // element force (stretch positive); the force on i opposes it
  Vec3 s1 = (dus + ss.kelvinLoad * h.shearKelvin) * ss.invC - ss.dOverC * s0;
  const double limit = friction_ * std::max(fn, 0.0);
  const double magnitude2 = s1.squaredNorm();
  if (magnitude2 > limit * limit) {
    s1 *= limit / std::sqrt(magnitude2);  // a slider in series takes the excess displacement
    h.flags |= kSliding;
  }
  h.shearKelvin = ss.kelvinDecay * h.shearKelvin + ss.kelvinGain * (s1 + s0);
  h.shearForce = -s1;
  return {fn, h.shearForce};
}

double BurgersLaw::criticalTimeStep(double effectiveMass, double sumRadii) const {
  return std::min(burgersCriticalTimeStep(normalElement(sumRadii), effectiveMass),
                  burgersCriticalTimeStep(shearElement(sumRadii), effectiveMass * 2.0 / 7.0));
}

double burgersCriticalTimeStep(const BurgersElement& e, double mass) {
  return 2.0 * std::sqrt(mass / e.maxwellStiffness);
}

}  // namespace hmadem
