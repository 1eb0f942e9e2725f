#include "hmadem/protocol/kneading_protocol.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hmadem/control/kneading_row.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/protocol/compaction_measures.hpp"

namespace hmadem::protocol {

std::vector<std::string> kneadingCurveColumns() {
  return {"height_min_mm", "height_max_mm", "wheel_load_N", "loaded_plate"};
}

namespace {

// Top of the particles under the strip x0 ≤ x ≤ x1 (m): where a plate laid on the mix lands.
double stripTop(const Particles& particles, double x0, double x1) {
  double top = 0.0;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const double x = particles.position[p].x(), r = particles.radius[p];
    if (x + r < x0 || x - r > x1) continue;
    top = std::max(top, particles.position[p].z() + r);
  }
  return top;
}

// Lays the row on the packing: plate i spans x from −L_row/2 + i·w, each face just above the
// particles under it; side faces only between plates (the box's end walls bound the row).
std::vector<control::KneadingPlate> layPlates(Scene& scene, const KneadingDefinition& k,
                                              const KneadingFrame& frame, double gap) {
  const double w = k.plateWidth_mm * units::mm, h = k.plateHeight_mm * units::mm;
  const double halfY = 0.5 * frame.width_m;
  const double x0 = -0.5 * w * k.plates;
  std::vector<control::KneadingPlate> plates(static_cast<std::size_t>(k.plates));
  for (int i = 0; i < k.plates; ++i) {
    const double left = x0 + i * w, right = left + w, centre = left + 0.5 * w;
    const double z = stripTop(scene.particles, left, right) + gap;
    control::KneadingPlate& plate = plates[static_cast<std::size_t>(i)];
    plate.face = scene.walls.size();
    scene.walls.push_back(makePlate(Vec3(centre, 0.0, z), -Vec3::UnitZ(), Vec3::UnitX(), 0.5 * w,
                                    halfY, false, "kneading plate " + std::to_string(i)));
    if (!k.plateSides) continue;
    const std::pair<double, Vec3> faces[] = {{left, -Vec3::UnitX()}, {right, Vec3::UnitX()}};
    for (const auto& [x, normal] : faces) {
      if ((i == 0 && x == left) || (i == k.plates - 1 && x == right)) continue;
      plate.sides.push_back(scene.walls.size());
      scene.walls.push_back(makePlate(Vec3(x, 0.0, z + 0.5 * h), normal, Vec3::UnitY(), halfY,
                                      0.5 * h, false, "kneading plate side"));
    }
  }
  return plates;
}

}  // namespace

KneadingResult compactKneading(Simulation& sim, const KneadingDefinition& kneading,
                               const KneadingFrame& frame, io::RunOutput& output) {
  Scene& scene = sim.scene();
  const double gap = std::max(kneading.platenGap_mm * units::mm, 2.5 * sim.neighborGrid().skin());
  control::KneadingRowParameters parameters;
  parameters.wheelLoad_N = kneading.wheelLoad_N;
  const double g = -scene.gravity.z();
  parameters.restLoad_N = kneading.plateWeight ? kneading.plateMass_kg * g : 0.0;
  parameters.seatLoad_N = std::max(
      parameters.restLoad_N, kneading.seatPressure_kPa * units::kPa * kneading.plateArea_m2());
  parameters.plateArea_m2 = kneading.plateArea_m2();
  parameters.gain = kneading.servoGain;
  parameters.maxSpeed_mm_s = kneading.servoMaxSpeed_mm_s;
  double largest = 0.0;
  for (std::size_t p = 0; p < scene.particles.size(); ++p) {
    largest = std::max(largest, scene.particles.radius[p]);
  }
  parameters.contactStiffness_N_per_m = maxStiffness(scene.wallLaw, 2.0 * largest);
  parameters.plateWidth_m = kneading.plateWidth_mm * units::mm;
  parameters.rowStart_m = -0.5 * parameters.plateWidth_m * kneading.plates;  // as layPlates
  parameters.wheel.cyclePeriod_s = kneading.cyclePeriod_s;
  // Seating: the wheel starts after seat_time_s; until then every plate is pushed by the seating
  // load (at least its weight), so each comes down onto the particles under it.
  parameters.wheel.startTime_s = scene.time + kneading.seatTime_s;
  const double t0 = parameters.wheel.startTime_s;
  const control::KneadingRow row(layPlates(scene, kneading, frame, gap), parameters);
  sim.addWallDriver(row);
  while (scene.time < t0) sim.step();
  output.log().print(
      "kneading: {} plates of {:.2f} mm seated for {:.3g} s; wheel load {:.1f} N ({:.1f} kPa), "
      "{:.3g} s per cycle",
      row.plateCount(), kneading.plateWidth_mm, kneading.seatTime_s, kneading.wheelLoad_N,
      kneading.platePressure_kPa, kneading.cyclePeriod_s);

  const double volume = totalParticleVolume(scene.particles);
  const auto wallStart = std::chrono::steady_clock::now();
  const std::uint64_t startStep = scene.step;
  KneadingResult result;
  double loadSum = 0.0;
  std::uint64_t samples = 0;
  auto record = [&](int pass) {
    sim.checkFinite();
    PassState s;
    s.pass = pass;
    s.time_s = scene.time;
    double sum = 0.0, lo = 1e300, hi = -1e300;
    for (int i = 0; i < row.plateCount(); ++i) {
      const double z = row.height_m(scene, i);
      sum += z;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    const double h = sum / row.plateCount();
    s.height_mm = units::toMm(h);
    s.heightMin_mm = units::toMm(lo);
    s.heightMax_mm = units::toMm(hi);
    s.air_voids_pct = airVoidsPct(volume, frame.area_m2, h, frame.ratios);
    s.wheelLoad_N = samples > 0 ? loadSum / static_cast<double>(samples) : 0.0;
    s.pressure_kPa = units::toKPa(s.wheelLoad_N / kneading.plateArea_m2());
    const double ke = sim.kineticEnergy();
    output.record({scene.time,
                   static_cast<double>(scene.step),
                   static_cast<double>(pass),
                   s.height_mm,
                   s.air_voids_pct,
                   100.0 - s.air_voids_pct,
                   s.pressure_kPa,
                   ke,
                   {s.heightMin_mm, s.heightMax_mm, s.wheelLoad_N,
                    static_cast<double>(row.parameters().wheel.plateUnderWheel(scene.time))}});
    output.log().print(
        "pass {}: height {:.3f} mm (plates {:.3f} to {:.3f}), air voids {:.3f} %, wheel {:.1f} N "
        "({:.1f} kPa)",
        pass, s.height_mm, s.heightMin_mm, s.heightMax_mm, s.air_voids_pct, s.wheelLoad_N,
        s.pressure_kPa);
    output.showProgress(scene, "knead", static_cast<double>(pass) / kneading.passes, pass,
                        s.height_mm, s.air_voids_pct, startStep, wallStart);
    result.curve.push_back(s);
    loadSum = 0.0;
    samples = 0;
  };

  record(0);
  output.snapshot(scene, 0.0, result.curve.back().height_mm);
  int done = 0;
  while (true) {
    const int plate = row.parameters().wheel.plateUnderWheel(scene.time);
    sim.step();
    loadSum += row.load_N(scene, plate);
    ++samples;
    const int now = row.parameters().wheel.pass(scene.time + 1e-9 * kneading.cyclePeriod_s);
    const bool low = kneading.stopHeight_mm > 0.0 &&
                     units::toMm(row.height_m(scene, plate)) <= kneading.stopHeight_mm;
    if (now > done || low) {
      done = now;
      record(now);
      if (low) {
        result.stopReason = "height";
        break;
      }
      if (done >= kneading.passes) {
        result.stopReason = "passes";
        break;
      }
    }
  }
  return result;
}

}  // namespace hmadem::protocol
