#include "hmadem/protocol/sgc_protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "hmadem/analysis/sphere_volumes.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/protocol/compaction_measures.hpp"

namespace hmadem::protocol {

using control::GyrationKinematics;

std::vector<std::string> sgcCurveColumns() {
  return {"air_voids_particles_pct", "inertial_number", "kinetic_to_work", "mold_tilt_deg"};
}

namespace {

double platenHeight(const Scene& scene) {
  return scene.walls[kTopPlaten].pose.position.z();
}

// Angle between the mold's axis and the vertical, the normal of the parallel platens (rad).
double moldTilt(const Scene& scene) {
  const Vec3 axis = scene.walls[kMold].pose.directionToWorld(Vec3::UnitZ());
  return std::acos(std::clamp(axis.z(), -1.0, 1.0));
}

// Air voids from the particle volumes between the platens (exact sphere caps cut at both
// platens), over the specimen's true volume: a horizontal section of the tilted mold is an
// ellipse of area A / cos θ. The document's tilted plate passes through the axis at the height,
// so its specimen volume is A·h and the caps are cut at the bottom only.
double particleVoidsPct(const Scene& scene, const SgcFrame& frame, double height_m,
                        GyrationKinematics kinematics) {
  const Particles& p = scene.particles;
  const bool real = kinematics == GyrationKinematics::Real;
  const double top = real ? height_m : std::numeric_limits<double>::max();
  double volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    volume += analysis::sphereSlabVolume(p.position[i].z(), p.radius[i], 0.0, top);
  }
  const double area = real ? frame.area_m2 / std::cos(moldTilt(scene)) : frame.area_m2;
  return airVoidsPct(volume, area, height_m, frame.ratios);
}

// The key that sets the mass scale of the compaction: the user's explicit scale, or the target
// inertial number the automatic scale follows.
std::string quasiStaticKey(const SgcDefinition& sgc) {
  return sgc.explicitMassScale ? "engine.inertial_mass_scale" : "sgc.target_inertial_number";
}

std::string quasiStaticAdvice(const SgcDefinition& sgc) {
  if (sgc.explicitMassScale) {
    return "lower engine.inertial_mass_scale (or remove it: the automatic scale follows "
           "sgc.target_inertial_number)";
  }
  return fmt::format(
      "lower sgc.target_inertial_number (now {:g}); the mass scale S = "
      "(I_target/I_1)^2 and the platen's strain-rate cap follow it",
      sgc.targetInertialNumber);
}

}  // namespace

SgcResult compactSgc(Simulation& sim, const SgcDefinition& sgc, const SgcFrame& frame,
                     io::RunOutput& output) {
  Scene& scene = sim.scene();
  const control::GyratoryMotionParameters& gyration = sgc.gyration;
  const bool gyrate = gyration.angle_deg > 0.0;
  const double lift_m =
      frame.radius_m * std::tan(5.0 * units::deg) + 2.0 * sim.neighborGrid().skin();
  if (gyrate && gyration.kinematics == GyrationKinematics::Real) {
    // The tilted mold's lower rim rises by R·tan θ on one side: let the mold reach below the
    // bottom platen so no gap opens there (the real mold also stands on the base plate).
    const double height = std::get<CylinderWall>(scene.walls[kMold].shape).height;
    scene.walls[kMold] =
        makeCylinderMold(frame.radius_m, height + lift_m, Vec3(0.0, 0.0, -lift_m), "mold");
  }
  // The platen starts more than a skin above the packing, so the neighbour list sees it before
  // it touches anything (see Simulation::updateNeighbours).
  const double gap = std::max(sgc.platenGap_mm * units::mm, 2.5 * sim.neighborGrid().skin());
  const double top = packingTop(scene.particles, 0.0) + gap;
  scene.walls.push_back(makePlane(Vec3(0.0, 0.0, top), -Vec3::UnitZ(), "top platen"));

  const control::ServoPlate servo(kTopPlaten, sgc.servo);
  sim.addWallDriver(servo);
  SgcResult result;
  PreloadSettings preload;
  preload.target_Pa = sgc.servo.pressure_kPa * units::kPa;
  preload.window_s = 0.02 * sgc.gyration.period_s();
  preload.tolerance = sgc.preloadTolerance;
  preload.maxTime_s = sgc.preloadMaxTime_s;
  result.preloaded = preloadServo(sim, servo, preload, result.preload_time_s);
  if (!result.preloaded) {
    output.warn(
        "preload_not_reached", "sgc.preload_max_time_s",
        fmt::format("the servo did not reach {:g} kPa within ±{:g} % in {:g} s of preload",
                    sgc.servo.pressure_kPa, 100.0 * sgc.preloadTolerance, sgc.preloadMaxTime_s));
  }
  output.log().print("sgc: platen placed at {:.2f} mm, preload {} after {:.3g} s ({:.1f} kPa)",
                     units::toMm(top), result.preloaded ? "reached" : "NOT reached",
                     result.preload_time_s, units::toKPa(servo.pressure_Pa(scene)));

  const double t0 = scene.time;
  const double period = gyration.period_s();
  if (gyrate && gyration.kinematics == GyrationKinematics::Real) {
    const Vec3 pivot(0.0, 0.0, 0.5 * platenHeight(scene));  // the specimen's centre
    sim.addWallDriver(control::MoldGyration(kMold, scene.walls[kMold].pose, pivot, gyration, t0));
  } else if (gyrate) {
    sim.addWallDriver(control::SeedPlateGyration(
        kTopPlaten, scene.walls[kTopPlaten].pose.orientation, gyration, t0));
  }

  const double volume = totalParticleVolume(scene.particles);
  const std::uint64_t startStep = scene.step;
  const auto wallStart = std::chrono::steady_clock::now();
  double pressureSum = servo.pressure_Pa(scene), work = 0.0, previousHeight = platenHeight(scene);
  std::uint64_t samples = 1;
  auto record = [&](double cycle) {
    sim.checkFinite();
    GyrationState s;
    s.gyration = static_cast<int>(std::floor(cycle + 1e-9));
    s.time_s = scene.time;
    const double h = platenHeight(scene);
    s.height_mm = units::toMm(h);
    s.air_voids_pct = airVoidsPct(volume, frame.area_m2, h, frame.ratios);
    s.air_voids_particles_pct = particleVoidsPct(scene, frame, h, gyration.kinematics);
    const double pressure = pressureSum / static_cast<double>(std::max<std::uint64_t>(1, samples));
    s.pressure_kPa = units::toKPa(pressure);
    const double elapsed = scene.time - t0;
    const double strainRate = elapsed > 0.0 ? std::abs(previousHeight - h) / (h * period) : 0.0;
    const double theta = gyrate ? control::tiltAngle(gyration, elapsed) : 0.0;
    const double shearRate = 2.0 * kPi * gyration.frequency_Hz() * std::tan(theta) + strainRate;
    s.inertial_number = inertialNumber(shearRate, frame.meanDiameter_m, frame.density_kg_m3,
                                       pressure, scene.inertialMassScale);
    const double ke = sim.kineticEnergy();
    s.kinetic_to_work = work > 0.0 ? ke / work : 0.0;
    output.record({scene.time,
                   static_cast<double>(scene.step),
                   cycle,
                   s.height_mm,
                   s.air_voids_pct,
                   100.0 - s.air_voids_pct,
                   s.pressure_kPa,
                   ke,
                   {s.air_voids_particles_pct, s.inertial_number, s.kinetic_to_work,
                    moldTilt(scene) / units::deg}});
    if (cycle > 0.0) {
      result.maxInertialNumber = std::max(result.maxInertialNumber, s.inertial_number);
      result.maxKineticToWork = std::max(result.maxKineticToWork, s.kinetic_to_work);
      if (s.inertial_number > sgc.warnInertialNumber || s.kinetic_to_work > sgc.warnKineticToWork) {
        ++result.quasiStaticWarnings;
        output.warn("quasi_static", quasiStaticKey(sgc),
                    fmt::format("gyration {} left the quasi-static regime (inertial number {:.3g} "
                                "> {:.3g} or kinetic/work {:.3g} > {:.3g}): {}",
                                s.gyration, s.inertial_number, sgc.warnInertialNumber,
                                s.kinetic_to_work, sgc.warnKineticToWork, quasiStaticAdvice(sgc)));
      }
    }
    // One impossible-density warning a row: the particle volumes are looked at when the height
    // alone did not already give one.
    if (s.air_voids_pct >= 0.0) {
      output.checkDensity(s.air_voids_particles_pct, cycle, "from the particle volumes");
    }
    output.log().print(
        "gyration {:.3g}: height {:.3f} mm, air voids {:.3f} % (particles {:.3f} %), "
        "{:.1f} kPa, I = {:.3g}, KE/W = {:.3g}",
        cycle, s.height_mm, s.air_voids_pct, s.air_voids_particles_pct, s.pressure_kPa,
        s.inertial_number, s.kinetic_to_work);
    if (std::find(sgc.snapshotGyrations.begin(), sgc.snapshotGyrations.end(), s.gyration) !=
            sgc.snapshotGyrations.end() &&
        cycle == std::floor(cycle)) {
      output.snapshot(scene, cycle, s.height_mm);
    }
    output.showProgress(scene, "gyrate", cycle / sgc.gyrations, cycle, s.height_mm, s.air_voids_pct,
                        startStep, wallStart);
    result.curve.push_back(s);
    pressureSum = 0.0;
    samples = 0;
    work = 0.0;
    previousHeight = h;
  };

  record(0.0);
  int done = 0;
  while (true) {
    sim.step();
    work += wallPower(scene) * scene.dt;
    pressureSum += servo.pressure_Pa(scene);
    ++samples;
    const int now = static_cast<int>(std::floor((scene.time - t0) / period + 1e-9));
    const bool low =
        sgc.stopHeight_mm > 0.0 && units::toMm(platenHeight(scene)) <= sgc.stopHeight_mm;
    if (now > done || low) {
      done = now;
      record(low ? (scene.time - t0) / period : static_cast<double>(now));
      if (low) {
        result.stopReason = "height";
        break;
      }
      if (done >= sgc.gyrations) {
        result.stopReason = "gyrations";
        break;
      }
    }
  }
  return result;
}

}  // namespace hmadem::protocol
