#include "hmadem/contact/coated_stone_law.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "hmadem/core/error.hpp"
#include "hmadem/core/units.hpp"

namespace hmadem {
namespace {

[[noreturn]] void reject(const char* key, const std::string& expected, const std::string& what) {
  throw InputError({"", key, std::nullopt, expected}, what);
}

}  // namespace

CoatedStoneLaw::CoatedStoneLaw(const BurgersLawParameters& mastic, const MasticFilmParameters& film,
                               const StoneCoreParameters& core)
    : mastic_(mastic), film_(film), core_(core) {
  if (!(film.thickness_m > 0.0) || !std::isfinite(film.thickness_m))
    reject("contact.film.thickness_um", "> 0",
           fmt::format("film thickness is {:g} µm", film.thickness_m / units::um));
  if (!(film.residual_m >= 0.0 && film.residual_m < film.thickness_m))
    reject("contact.film.residual_um",
           fmt::format("0 <= residual < thickness ({:g} µm)", film.thickness_m / units::um),
           fmt::format("residual film is {:g} µm", film.residual_m / units::um));
  if (!(film.yieldStress_Pa >= 0.0) || !std::isfinite(film.yieldStress_Pa))
    reject("contact.film.yield_stress_kPa", "> 0 (0: the film does not yield)",
           fmt::format("film yield stress is {:g} kPa", film.yieldStress_Pa / units::kPa));
  if (!(film.slipCompaction >= 0.0) || !std::isfinite(film.slipCompaction))
    reject("contact.film.slip_compaction", ">= 0",
           fmt::format("film slip compaction is {:g}", film.slipCompaction));
  if (!(film.slipCompactionDecay >= 0.0 && film.slipCompactionDecay <= 1.0))
    reject("contact.film.slip_compaction_decay", "0 < θ0 <= 1 (0: no fall-off)",
           fmt::format("slip compaction decay is {:g}", film.slipCompactionDecay));
  if (!(film.slipCompactionAirExponent >= 0.0 && film.slipCompactionAirExponent <= 10.0))
    reject("contact.film.slip_compaction_air_exponent", "0 < m <= 10 (0: none)",
           fmt::format("slip compaction air exponent is {:g}", film.slipCompactionAirExponent));
  const double stiffness =
      mastic.scaleWithRadii ? core.youngsModulus_GPa * units::GPa : core.stiffness_N_per_m;
  if (!(stiffness > 0.0) || !std::isfinite(stiffness))
    reject(mastic.scaleWithRadii ? "contact.core.youngs_modulus_GPa" : "core stiffness", "> 0",
           fmt::format("stone core stiffness is {:g}", stiffness));
  if (!(core.poisson > -1.0 && core.poisson < 0.5))
    reject("contact.core.poisson", "-1 < ν < 0.5", fmt::format("ν is {:g}", core.poisson));
  if (!(core.friction_angle_deg >= 0.0 && core.friction_angle_deg < 90.0))
    reject("contact.core.friction_angle_deg", "0 <= φ < 90",
           fmt::format("friction angle is {:g}", core.friction_angle_deg));
  residualRatio_ = film.residual_m / film.thickness_m;
  coreStiffness_ = stiffness;
  coreShearRatio_ = 1.0 / (2.0 * (1.0 + core.poisson));
  coreFriction_ = std::tan(core.friction_angle_deg * units::deg);
  slipOutflow_ = film.slipCompactionAirExponent > 0.0 ? 0.0 : 1.0;
}

void CoatedStoneLaw::setPoreAirShare(double share) {
  if (film_.slipCompactionAirExponent > 0.0)
    slipOutflow_ = std::pow(std::clamp(share, 0.0, 1.0), film_.slipCompactionAirExponent);
}

double CoatedStoneLaw::maxStiffness(double sumRadii) const {
  return mastic_.maxStiffness(sumRadii) +
         coreStiffness(sumRadii) * std::max(1.0, 3.5 * coreShearRatio_);
}

double CoatedStoneLaw::criticalTimeStep(double effectiveMass, double sumRadii) const {
  return 2.0 * std::sqrt(effectiveMass / maxStiffness(sumRadii));
}

double filmCreepCompression(const rheology::BurgersParameters& e, double force, double allowance,
                            double t) {
  const double tau = e.kelvinViscosity / e.kelvinStiffness;
  const double lambda = force / (e.maxwellViscosity * allowance);
  const double a = allowance - force / e.maxwellStiffness - force / e.kelvinStiffness;
  const double b = force / e.kelvinStiffness;
  const double kelvin = b * (1.0 - std::exp(-t / tau));
  const double rateGap = lambda - 1.0 / tau;
  const double transient =
      std::abs(rateGap * tau) < 1e-9
          ? lambda * b * t * std::exp(-lambda * t)
          : lambda * b / rateGap * (std::exp(-t / tau) - std::exp(-lambda * t));
  const double dashpot = a * (1.0 - std::exp(-lambda * t)) + transient;
  return force / e.maxwellStiffness + kelvin + dashpot;
}

}  // namespace hmadem
