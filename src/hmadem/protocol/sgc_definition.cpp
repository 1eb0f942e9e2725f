#include "hmadem/protocol/sgc_definition.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hmadem/core/units.hpp"
#include "hmadem/io/key_order.hpp"
#include "hmadem/motion/density_scaling.hpp"

namespace hmadem::protocol {

using io::IntRange;
using io::Range;

SgcDefinition readSgc(io::ScenarioReader& reader, const specimen::SceneDefinition& scene) {
  SgcDefinition d;
  auto& g = d.gyration;
  // 0° is static compression without gyration; 5° and more is no gyratory compactor.
  g.angle_deg = reader.number("sgc.angle_deg", Range::closedOpen(0.0, 5.0), g.angle_deg);
  g.speed_rpm = reader.number("sgc.speed_rpm", Range::open(0.0, 600.0), g.speed_rpm);
  g.rampGyrations = reader.number("sgc.ramp_gyrations", Range::closed(0.0, 10.0), g.rampGyrations);
  g.kinematics = reader.choice("sgc.kinematics", {"real", "seed"}, "real") == "seed"
                     ? control::GyrationKinematics::Seed
                     : control::GyrationKinematics::Real;
  auto& s = d.servo;
  s.pressure_kPa = reader.number("sgc.pressure_kPa", Range::open(0.0, 1e5), s.pressure_kPa);
  s.gain = reader.number("sgc.servo_gain", Range::openClosed(0.0, 1.0), s.gain);
  s.maxSpeed_mm_s =
      reader.number("sgc.servo_max_speed_mm_s", Range::open(0.0, 1e4), s.maxSpeed_mm_s);
  s.area_m2 = scene.mold.crossSection_m2();
  d.ram = reader.choice("sgc.platen", {"ram", "servo"}, "ram") == "ram";
  if (reader.has("sgc.ram_mass_kg") && !d.ram) {
    throw InputError(reader.context("sgc.ram_mass_kg", "only with sgc.platen = \"ram\""),
                     "a ram mass for a platen the servo drives");
  }
  d.ramMass_kg = reader.number("sgc.ram_mass_kg", Range::open(0.0, 1e4), d.ramMass_kg);
  // The mastic's volume limit (its coarse volume is the specimen's, set when the stages start).
  if (scene.mix.pores) s.pores.pores = *scene.mix.pores;
  d.filmOutflow = scene.film.slipCompactionAirExponent > 0.0;
  specimen::requireFilmOutflow(reader, scene.film,
                               scene.mix.pores
                                   ? ""
                                   : "the film's outflow into the air voids needs the mastic's "
                                     "pores: a [mix] file with pore_pressure = true");
  d.explicitStrainRate = reader.has("sgc.servo_max_strain_rate_1_s");
  s.maxStrainRate_1_s =
      reader.number("sgc.servo_max_strain_rate_1_s", Range::nonNegative(), s.maxStrainRate_1_s);

  d.nIni = static_cast<int>(reader.integer("sgc.n_ini", IntRange::closed(1, 100000), d.nIni));
  d.nDes = static_cast<int>(reader.integer("sgc.n_des", IntRange::closed(1, 100000), d.nDes));
  d.nMax = static_cast<int>(reader.integer("sgc.n_max", IntRange::closed(1, 100000), d.nMax));
  io::requireOrder(reader, "sgc.n_ini", d.nIni, "sgc.n_des", d.nDes);
  io::requireOrder(reader, "sgc.n_des", d.nDes, "sgc.n_max", d.nMax);
  d.gyrations =
      static_cast<int>(reader.integer("sgc.gyrations", IntRange::closed(1, 100000), d.nMax));
  d.stopHeight_mm = reader.number("sgc.stop_height_mm", Range::nonNegative(), 0.0);
  d.platenGap_mm = reader.number("sgc.platen_gap_mm", Range::closed(0.0, 100.0), d.platenGap_mm);
  d.preloadMaxTime_s =
      reader.number("sgc.preload_max_time_s", Range::positive(), d.preloadMaxTime_s);
  d.preloadTolerance =
      reader.number("sgc.preload_tolerance", Range::open(0.0, 1.0), d.preloadTolerance);
  d.targetInertialNumber =
      reader.number("sgc.target_inertial_number", Range::open(0.0, 1.0), d.targetInertialNumber);
  d.warnInertialNumber =
      reader.number("sgc.warn_inertial_number", Range::open(0.0, 10.0), d.warnInertialNumber);
  d.warnKineticToWork =
      reader.number("sgc.warn_kinetic_to_work", Range::open(0.0, 10.0), d.warnKineticToWork);
  d.explicitMassScale = reader.has("engine.inertial_mass_scale");
  if (reader.has("sgc.snapshot_gyrations")) {
    for (double n : reader.numbers("sgc.snapshot_gyrations", Range::closed(0.0, 100000.0), 1)) {
      d.snapshotGyrations.push_back(static_cast<int>(std::lround(n)));
    }
  } else {
    for (int n : {d.nIni, d.nDes, d.nMax}) {
      if (n <= d.gyrations) d.snapshotGyrations.push_back(n);
    }
  }

  // The mold must hold the largest particle (also checked by the particle readers) and, for the
  // document's variant, the tilted plate must stay inside the mold's height.
  const double largest_mm = scene.particles.diameterMax_mm;
  const double inner_mm = scene.mold.shape == specimen::MoldShape::Cylinder
                              ? scene.mold.diameter_mm
                              : std::min(scene.mold.length_mm, scene.mold.width_mm);
  if (largest_mm >= inner_mm) {
    throw InputError(reader.context("mold.diameter_mm", "> the largest particle (" +
                                                            std::to_string(largest_mm) + " mm)"),
                     "the mold is smaller than the largest particle");
  }
  if (scene.mold.shape != specimen::MoldShape::Cylinder) {
    throw InputError(reader.context("mold.shape", "cylinder"),
                     "the gyratory compactor needs a cylinder mold");
  }
  return d;
}

double designShearRate(const control::GyratoryMotionParameters& gyration) {
  const double f = gyration.frequency_Hz();
  // Static compression (angle 0) is scaled as the standard 1.25° gyration is, so that runs with
  // and without gyration share one mass scale and differ only in the motion.
  const double angle_deg = gyration.angle_deg > 0.0 ? gyration.angle_deg : 1.25;
  return 2.0 * kPi * f * std::tan(angle_deg * units::deg) + 0.01 * f;
}

double meanDiameter(const specimen::ParticleDefinition& particles) {
  if (particles.diameters_m.empty()) {
    return 0.5 * (particles.diameterMin_mm + particles.diameterMax_mm) * units::mm;
  }
  double sum = 0.0;
  for (double d : particles.diameters_m) sum += d;
  return sum / static_cast<double>(particles.diameters_m.size());
}

double quasiStaticStrainRate(const SgcDefinition& sgc, const specimen::SceneDefinition& scene,
                             double massScale) {
  return rateForInertialNumber(sgc.targetInertialNumber, meanDiameter(scene.particles),
                               scene.particles.density_kg_m3, sgc.servo.pressure_kPa * units::kPa,
                               massScale);
}

double automaticMassScale(const SgcDefinition& sgc, const specimen::SceneDefinition& scene) {
  return massScaleForInertialNumber(sgc.targetInertialNumber, designShearRate(sgc.gyration),
                                    meanDiameter(scene.particles), scene.particles.density_kg_m3,
                                    sgc.servo.pressure_kPa * units::kPa);
}

}  // namespace hmadem::protocol
