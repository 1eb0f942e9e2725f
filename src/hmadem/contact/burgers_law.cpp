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
  invShearFactor_ = 1.0 / shearFactor_;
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

double BurgersLaw::criticalTimeStep(double effectiveMass, double sumRadii) const {
  return std::min(burgersCriticalTimeStep(normalElement(sumRadii), effectiveMass),
                  burgersCriticalTimeStep(shearElement(sumRadii), effectiveMass * 2.0 / 7.0));
}

double burgersCriticalTimeStep(const BurgersElement& e, double mass) {
  return 2.0 * std::sqrt(mass / e.maxwellStiffness);
}

}  // namespace hmadem
