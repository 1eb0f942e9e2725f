#include "hmadem/protocol/settle_stage.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>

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
  d.restHeightChange_mm =
      reader.number("settle.rest_height_change_mm", Range::closed(0.0, 100.0), 0.0);
  if (d.restHeightChange_mm > 0.0) {
    d.restWindow_s =
        reader.number("settle.rest_window_s", Range::open(0.0, d.maxTime_s), d.restWindow_s);
  } else if (reader.has("settle.rest_window_s")) {
    reader.fail("settle.rest_window_s", "a window for a height rule that is off",
                "settle.rest_height_change_mm > 0 with it");
  }
  return d;
}

SpecimenFrame specimenFrame(const specimen::SceneDefinition& definition) {
  SpecimenFrame frame;
  frame.area_m2 = definition.mold.crossSection_m2();
  frame.bottomWall = 0;
  frame.ratios = definition.mix.ratios;
  return frame;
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

// What the stage measures from its start.
struct SettleClock {
  double eRef = 0.0;
  std::uint64_t recordEvery = 1, snapshotEvery = 0, startStep = 0;
  double startTime = 0.0, volume = 0.0;
  double windowStart_s = 0.0, windowHeight_m = -1.0;  // the height rule's window (-1: none yet)
};

}  // namespace

Stage settleStage(const SettleDefinition& definition, const SpecimenFrame& frame,
                  io::RunOutput& output, SettleResult& result) {
  auto clock = std::make_shared<SettleClock>();
  Stage stage;
  stage.name = "settle";
  stage.output = &output;
  stage.scaling = [S = definition.massScale](const StepScaling& before) {
    return heavierParticles(before, S);
  };
  stage.restoresScaling = true;
  stage.begin = [=, &output](Simulation& sim) {
    const Scene& scene = sim.scene();
    clock->eRef = referenceEnergy(scene);
    clock->recordEvery = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(definition.recordInterval_s / scene.dt)));
    clock->snapshotEvery = definition.snapshotInterval_s > 0.0
                               ? std::max<std::uint64_t>(
                                     1, static_cast<std::uint64_t>(
                                            std::llround(definition.snapshotInterval_s / scene.dt)))
                               : 0;
    clock->startTime = scene.time;
    clock->startStep = scene.step;
    clock->volume = solidVolume_m3(scene);
    output.log().print(
        "settle: {} particles, dt = {:.4g} s, mass and weight x {:.4g}, E_ref = {:.4g} J, "
        "criterion KE < {:.3g} E_ref",
        scene.particles.size(), scene.dt, definition.massScale, clock->eRef,
        definition.kineticEnergyRatio);
  };
  stage.open = [](const Scene&) {
    StepVerdict v;
    v.snapshot = true;
    return v;
  };
  stage.persist = [=, &result](StateArchive& archive) {
    archive.value(*clock);
    archive.value(result);
  };
  stage.clock = [=](const Scene& scene) {
    const std::uint64_t done = scene.step - clock->startStep;
    const bool last = scene.time - clock->startTime >= definition.maxTime_s;
    StepVerdict v;
    if (done % clock->recordEvery != 0 && !last) {
      v.snapshot = clock->snapshotEvery != 0 && done % clock->snapshotEvery == 0;
      return v;
    }
    v.record = true;
    if (last) v.stop = "max_time";
    return v;
  };
  stage.height_m = [=](const Scene& scene) { return packingTop(scene.particles, frame.bottom_m); };
  stage.row = [=](Simulation& sim, double) {
    const Scene& scene = sim.scene();
    const double height = packingTop(scene.particles, frame.bottom_m);
    const double voids = airVoidsPct(clock->volume, frame.area_m2, height, frame.ratios);
    const double pressure = -scene.walls[frame.bottomWall].force.z() / frame.area_m2;
    return curveRow(scene, 0.0, height, voids, pressure, sim.kineticEnergy());
  };
  stage.recorded = [=, &result](Simulation& sim, const io::CurveRow& row) -> std::string {
    result.kineticEnergyRatio = row.kinetic_energy_J / clock->eRef;
    result.height_m = packingTop(sim.scene().particles, frame.bottom_m);
    result.time_s = sim.scene().time - clock->startTime;
    if (result.time_s >= definition.minTime_s &&
        result.kineticEnergyRatio < definition.kineticEnergyRatio) {
      result.settled = true;
      return "at_rest";
    }
    if (definition.restHeightChange_mm > 0.0 && result.time_s >= definition.minTime_s) {
      if (clock->windowHeight_m < 0.0) {
        clock->windowStart_s = result.time_s;
        clock->windowHeight_m = result.height_m;
      } else if (result.time_s - clock->windowStart_s >=  // the window ends at its nearest row
                 definition.restWindow_s -
                     0.5 * static_cast<double>(clock->recordEvery) * sim.scene().dt) {
        if (std::abs(result.height_m - clock->windowHeight_m) <
            definition.restHeightChange_mm * units::mm) {
          result.settled = true;
          result.byHeight = true;
          return "at_rest";
        }
        clock->windowStart_s = result.time_s;
        clock->windowHeight_m = result.height_m;
      }
    }
    return "";
  };
  stage.progress = [=](const Scene& scene, double) {
    return (scene.time - clock->startTime) / definition.maxTime_s;
  };
  stage.end = [=, &result, &output](Simulation&, const std::string&) {
    if (result.settled) {
      output.log().print("settle: at rest after {:.4g} s (KE/E_ref = {:.3g}{})", result.time_s,
                         result.kineticEnergyRatio,
                         result.byHeight
                             ? fmt::format("; by height: the top moved < {:g} mm in {:g} s",
                                           definition.restHeightChange_mm, definition.restWindow_s)
                             : std::string());
      return;
    }
    output.warn("not_settled", "settle.max_time_s",
                fmt::format("settle did not reach KE/E_ref < {:.3g} within settle.max_time_s "
                            "{:.4g} s (now {:.3g}): the packing is still moving; "
                            "raise settle.max_time_s or settle.kinetic_energy_ratio",
                            definition.kineticEnergyRatio, definition.maxTime_s,
                            result.kineticEnergyRatio));
  };
  return stage;
}

}  // namespace hmadem::protocol
