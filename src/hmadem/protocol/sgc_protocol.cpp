#include "hmadem/protocol/sgc_protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "hmadem/analysis/sphere_volumes.hpp"
#include "hmadem/control/ram_plate.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/motion/density_scaling.hpp"
#include "hmadem/protocol/compaction_measures.hpp"

namespace hmadem::protocol {

using control::GyrationKinematics;

std::vector<std::string> sgcCurveColumns() {
  return {"air_voids_particles_pct", "inertial_number", "kinetic_to_work", "mold_tilt_deg",
          "mastic_pressure_kPa"};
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

// Which drives the top platen: the servo, or (sgc.platen = "ram", from the gyrations on) the ram.
using RamSwitch = std::shared_ptr<bool>;

// The top platen placed and loaded by the servo, the mold first lengthened below the bottom
// platen for the real kinematics' tilt. Its driver is the ram's once `ram` is set.
Stage preloadPlaten(const SgcDefinition& sgc, const SgcFrame& frame, io::RunOutput& output,
                    SgcTally& tally, const RamSwitch& ram) {
  const control::ServoPlate servo(kTopPlaten, sgc.servo);
  const control::RamPlate ramPlate(servo, sgc.ramMass_kg);
  auto driver = [=](Scene& scene) {
    if (*ram) {
      ramPlate(scene);
    } else {
      servo(scene);
    }
  };
  PreloadSettings preload;
  preload.target_Pa = sgc.servo.pressure_kPa * units::kPa;
  preload.window_s = 0.02 * sgc.gyration.period_s();
  preload.tolerance = sgc.preloadTolerance;
  preload.maxTime_s = sgc.preloadMaxTime_s;
  const PlatenSeat seat{
      sgc.platenGap_mm,
      "top platen",
      "sgc: platen",
      "preload",
      "sgc.preload_max_time_s",
      fmt::format("the servo did not reach {:g} kPa within ±{:g} % in {:g} s of preload",
                  sgc.servo.pressure_kPa, 100.0 * sgc.preloadTolerance, sgc.preloadMaxTime_s)};
  Stage stage = seatPlaten(servo, preload, seat, driver, output, tally.preload);
  const bool tilts =
      sgc.gyration.angle_deg > 0.0 && sgc.gyration.kinematics == GyrationKinematics::Real;
  stage.begin = [=, begin = std::move(stage.begin)](Simulation& sim) {
    Scene& scene = sim.scene();
    if (tilts) {
      // The tilted mold's lower rim rises by R·tan θ on one side: let the mold reach below the
      // bottom platen so no gap opens there (the real mold also stands on the base plate).
      const double lift_m =
          frame.radius_m * std::tan(5.0 * units::deg) + 2.0 * sim.neighborGrid().skin();
      const double height = std::get<CylinderWall>(scene.walls[kMold].shape).height;
      scene.walls[kMold] =
          makeCylinderMold(frame.radius_m, height + lift_m, Vec3(0.0, 0.0, -lift_m), "mold");
    }
    begin(sim);
  };
  return stage;
}

// What a gyration's row is measured from since the last row.
struct GyrationMeasures {
  double t0 = 0.0, volume = 0.0, pressureSum = 0.0, work = 0.0, previousHeight = 0.0;
  std::uint64_t samples = 1;
  int done = 0;
  Pose start;  // the gyrated wall's pose when the gyration began (its driver's start)
  Vec3 pivot = Vec3::Zero();
};

// The gyration's wall driver, from the pose and time it began at; and, for a film whose slip
// compaction flows into the air voids, the driver that hands it their share under the platen.
// The film compacts by slip in the gyrations only: in the preload, the stones' rearrangement
// (slips of the order of their size) used up the film before N = 0 (docs/validation/sgc.md, "A
// slip compaction that flows into the air voids").
void addGyration(Simulation& sim, const SgcDefinition& sgc, const control::ServoPlate& servo,
                 const GyrationMeasures& m, const RamSwitch& ram) {
  *ram = sgc.ram;
  const control::GyratoryMotionParameters& gyration = sgc.gyration;
  if (gyration.angle_deg > 0.0) {
    if (gyration.kinematics == GyrationKinematics::Real) {
      sim.addWallDriver(control::MoldGyration(kMold, m.start, m.pivot, gyration, m.t0));
    } else {
      sim.addWallDriver(
          control::SeedPlateGyration(kTopPlaten, m.start.orientation, gyration, m.t0));
    }
  }
  if (sgc.filmOutflow)
    sim.addWallDriver(control::FilmOutflow{servo.parameters().pores, kTopPlaten});
}

Stage gyrate(const SgcDefinition& sgc, const SgcFrame& frame, io::RunOutput& output,
             SgcTally& tally, const RamSwitch& ram) {
  const control::GyratoryMotionParameters& gyration = sgc.gyration;
  const bool gyrate = gyration.angle_deg > 0.0;
  const double period = gyration.period_s();
  const control::ServoPlate servo(kTopPlaten, sgc.servo);
  auto m = std::make_shared<GyrationMeasures>();
  Stage stage;
  stage.name = "gyrate";
  stage.output = &output;
  stage.wholeCycles = true;
  stage.begin = [=](Simulation& sim) {
    Scene& scene = sim.scene();
    m->t0 = scene.time;
    const bool real = gyration.kinematics == GyrationKinematics::Real;
    m->start = scene.walls[real ? kMold : kTopPlaten].pose;
    m->pivot = Vec3(0.0, 0.0, 0.5 * platenHeight(scene));  // the specimen's centre
    addGyration(sim, sgc, servo, *m, ram);
    m->volume = solidVolume_m3(scene);
    m->pressureSum = servo.pressure_Pa(scene);
    m->previousHeight = platenHeight(scene);
  };
  auto isSnapshot = [&sgc](double cycle) {
    const int n = static_cast<int>(std::floor(cycle + 1e-9));
    return std::find(sgc.snapshotGyrations.begin(), sgc.snapshotGyrations.end(), n) !=
               sgc.snapshotGyrations.end() &&
           cycle == std::floor(cycle);
  };
  stage.open = [=](const Scene&) { return StepVerdict{true, false, isSnapshot(0.0), 0.0, ""}; };
  stage.persist = [=, &tally](StateArchive& archive) {
    archive.value(*m);
    archive.value(tally);
  };
  stage.resume = [=, &sgc](Simulation& sim) { addGyration(sim, sgc, servo, *m, ram); };
  stage.afterStep = [=, &tally](const Scene& scene) {
    m->work += wallPower(scene) * scene.dt;
    m->pressureSum += servo.pressure_Pa(scene);
    tally.maxPorePressure_Pa = std::max(tally.maxPorePressure_Pa, servo.porePressure_Pa(scene));
    ++m->samples;
  };
  stage.clock = [=, &sgc](const Scene& scene) {
    const int now = static_cast<int>(std::floor((scene.time - m->t0) / period + 1e-9));
    const bool low =
        sgc.stopHeight_mm > 0.0 && units::toMm(platenHeight(scene)) <= sgc.stopHeight_mm;
    StepVerdict v;
    if (now <= m->done && !low) return v;
    m->done = now;
    v.record = true;
    v.cycle = low ? (scene.time - m->t0) / period : static_cast<double>(now);
    v.snapshot = isSnapshot(v.cycle);
    if (low) {
      v.stop = "height";
    } else if (m->done >= sgc.gyrations) {
      v.stop = "gyrations";
    }
    return v;
  };
  stage.height_m = platenHeight;
  stage.row = [=](Simulation& sim, double cycle) {
    const Scene& scene = sim.scene();
    const double h = platenHeight(scene);
    const double voids = airVoidsPct(m->volume, frame.area_m2, h, frame.ratios);
    const double pressure =
        m->pressureSum / static_cast<double>(std::max<std::uint64_t>(1, m->samples));
    const double elapsed = scene.time - m->t0;
    const double strainRate = elapsed > 0.0 ? std::abs(m->previousHeight - h) / (h * period) : 0.0;
    const double theta = gyrate ? control::tiltAngle(gyration, elapsed) : 0.0;
    const double shearRate = 2.0 * kPi * gyration.frequency_Hz() * std::tan(theta) + strainRate;
    const double ke = sim.kineticEnergy();
    return curveRow(
        scene, cycle, h, voids, pressure, ke,
        {particleVoidsPct(scene, frame, h, gyration.kinematics),
         inertialNumber(shearRate, frame.meanDiameter_m * sizeScaledDiameterRatio(scene.particles),
                        frame.density_kg_m3, pressure, scene.inertialMassScale),
         m->work > 0.0 ? ke / m->work : 0.0, moldTilt(scene) / units::deg,
         units::toKPa(servo.porePressure_Pa(scene))});
  };
  stage.recorded = [=, &sgc, &output, &tally](Simulation& sim, const io::CurveRow& row) {
    const double cycle = row.cycle, particleVoids = row.extra[0];
    const double inertial = row.extra[1], kineticToWork = row.extra[2];
    if (cycle > 0.0) {
      tally.maxInertialNumber = std::max(tally.maxInertialNumber, inertial);
      tally.maxKineticToWork = std::max(tally.maxKineticToWork, kineticToWork);
      if (inertial > sgc.warnInertialNumber || kineticToWork > sgc.warnKineticToWork) {
        ++tally.quasiStaticWarnings;
        output.warn("quasi_static", quasiStaticKey(sgc),
                    fmt::format("gyration {} left the quasi-static regime (inertial number {:.3g} "
                                "> {:.3g} or kinetic/work {:.3g} > {:.3g}): {}",
                                static_cast<int>(std::floor(cycle + 1e-9)), inertial,
                                sgc.warnInertialNumber, kineticToWork, sgc.warnKineticToWork,
                                quasiStaticAdvice(sgc)));
      }
    }
    // One impossible-density warning a row: the particle volumes are looked at when the height
    // alone did not already give one.
    if (row.air_voids_pct >= 0.0) {
      output.checkDensity(particleVoids, cycle, "from the particle volumes");
    }
    output.log().print(
        "gyration {:.3g}: height {:.3f} mm, air voids {:.3f} % (particles {:.3f} %), "
        "{:.1f} kPa, I = {:.3g}, KE/W = {:.3g}",
        cycle, row.height_mm, row.air_voids_pct, particleVoids, row.pressure_kPa, inertial,
        kineticToWork);
    m->pressureSum = 0.0;
    m->samples = 0;
    m->work = 0.0;
    m->previousHeight = platenHeight(sim.scene());
    return std::string();
  };
  stage.progress = [&sgc](const Scene&, double cycle) { return cycle / sgc.gyrations; };
  return stage;
}

}  // namespace

std::vector<Stage> sgcStages(const SgcDefinition& sgc, const SgcFrame& frame, io::RunOutput& output,
                             SgcTally& tally) {
  std::vector<Stage> stages;
  const auto ram = std::make_shared<bool>(false);
  stages.push_back(preloadPlaten(sgc, frame, output, tally, ram));
  stages.push_back(gyrate(sgc, frame, output, tally, ram));
  return stages;
}

}  // namespace hmadem::protocol
