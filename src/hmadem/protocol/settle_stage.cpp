#include "hmadem/protocol/settle_stage.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "hmadem/core/units.hpp"
#include "hmadem/io/key_order.hpp"

namespace hmadem::protocol {

using io::Range;

SettleDefinition readSettle(io::ScenarioReader& reader) {
  SettleDefinition d;
  d.maxTime_s = reader.number("settle.max_time_s", Range::positive(), d.maxTime_s);
  d.minTime_s = reader.number("settle.min_time_s", Range::nonNegative(), d.minTime_s);
  io::requireOrder(reader, "settle.min_time_s", d.minTime_s, "settle.max_time_s", d.maxTime_s);
  d.kineticEnergyRatio =
      reader.number("settle.kinetic_energy_ratio", Range::open(0.0, 1.0), d.kineticEnergyRatio);
  d.recordInterval_s =
      reader.number("output.record_interval_s", Range::positive(), d.recordInterval_s);
  d.snapshotInterval_s =
      reader.number("output.snapshot_interval_s", Range::nonNegative(), d.snapshotInterval_s);
  d.massScale = reader.number("settle.mass_scale", Range::closed(1.0, 1e4), d.massScale);
  return d;
}

namespace {

double referenceEnergy(const Scene& scene) {
  const Particles& p = scene.particles;
  double mass = 0.0, diameter = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    diameter += 2.0 * p.radius[i];
  }
  const double n = static_cast<double>(p.size());
  const double g = std::max(scene.gravity.norm(), 1e-12);
  return n * (mass / n) * g * (diameter / n);
}

// Inertia and weight × S for the settle stage; the destructor puts the scene back.
class HeavierParticles {
 public:
  HeavierParticles(Scene& scene, double scale)
      : scene_(scene), gravity_(scene.gravity), massScale_(scene.inertialMassScale), dt_(scene.dt) {
    scene.gravity *= scale;
    scene.inertialMassScale *= scale;
    scene.dt *= std::sqrt(scale);  // every mass × S: every √(m/k) × √S
  }
  ~HeavierParticles() {
    scene_.gravity = gravity_;
    scene_.inertialMassScale = massScale_;
    scene_.dt = dt_;
  }
  HeavierParticles(const HeavierParticles&) = delete;
  HeavierParticles& operator=(const HeavierParticles&) = delete;

 private:
  Scene& scene_;
  Vec3 gravity_;
  double massScale_;
  double dt_;
};

}  // namespace

SettleResult settle(Simulation& sim, const SettleDefinition& definition, const SpecimenFrame& frame,
                    io::RunOutput& output) {
  const HeavierParticles heavier(sim.scene(), definition.massScale);
  const Scene& scene = sim.scene();
  const double eRef = referenceEnergy(scene);
  const auto recordEvery = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(definition.recordInterval_s / scene.dt)));
  const auto snapshotEvery =
      definition.snapshotInterval_s > 0.0
          ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(
                                           std::llround(definition.snapshotInterval_s / scene.dt)))
          : 0;
  const double startTime = scene.time;
  const std::uint64_t startStep = scene.step;
  const auto wallStart = std::chrono::steady_clock::now();
  const double volume = totalParticleVolume(scene.particles);

  SettleResult result;
  output.snapshot(scene, 0.0, units::toMm(packingTop(scene.particles, frame.bottom_m)));
  output.log().print(
      "settle: {} particles, dt = {:.4g} s, mass and weight x {:.4g}, E_ref = {:.4g} J, criterion "
      "KE < {:.3g} E_ref",
      scene.particles.size(), scene.dt, definition.massScale, eRef, definition.kineticEnergyRatio);
  while (true) {
    sim.step();
    const std::uint64_t done = scene.step - startStep;
    const double elapsed = scene.time - startTime;
    const bool last = elapsed >= definition.maxTime_s;
    if (done % recordEvery != 0 && !last) {
      if (snapshotEvery != 0 && done % snapshotEvery == 0) {
        output.snapshot(scene, 0.0, units::toMm(packingTop(scene.particles, frame.bottom_m)));
      }
      continue;
    }
    sim.checkFinite();
    const double ke = sim.kineticEnergy();
    const double height = packingTop(scene.particles, frame.bottom_m);
    const double voids = airVoidsPct(volume, frame.area_m2, height, frame.ratios);
    const double pressure = -scene.walls[frame.bottomWall].force.z() / frame.area_m2;
    output.record({scene.time,
                   static_cast<double>(scene.step),
                   0.0,
                   units::toMm(height),
                   voids,
                   100.0 - voids,
                   units::toKPa(pressure),
                   ke,
                   {}});
    output.showProgress(scene, "settle", elapsed / definition.maxTime_s, 0.0, units::toMm(height),
                        voids, startStep, wallStart);

    result.kineticEnergyRatio = ke / eRef;
    result.height_m = height;
    result.time_s = elapsed;
    if (elapsed >= definition.minTime_s &&
        result.kineticEnergyRatio < definition.kineticEnergyRatio) {
      result.settled = true;
      break;
    }
    if (last) break;
  }
  if (result.settled) {
    output.log().print("settle: at rest after {:.4g} s (KE/E_ref = {:.3g})", result.time_s,
                       result.kineticEnergyRatio);
  } else {
    output.warn("not_settled", "settle.max_time_s",
                fmt::format("settle did not reach KE/E_ref < {:.3g} within settle.max_time_s "
                            "{:.4g} s (now {:.3g}): the packing is still moving; "
                            "raise settle.max_time_s or settle.kinetic_energy_ratio",
                            definition.kineticEnergyRatio, definition.maxTime_s,
                            result.kineticEnergyRatio));
  }
  return result;
}

}  // namespace hmadem::protocol
