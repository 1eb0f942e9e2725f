#include "hmadem/protocol/kneading_protocol.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>

#include "hmadem/control/kneading_row.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/protocol/compaction_measures.hpp"
#include "hmadem/protocol/compaction_run.hpp"

namespace hmadem::protocol {

std::vector<std::string> kneadingCurveColumns() {
  return {"height_min_mm", "height_max_mm", "wheel_load_N", "loaded_plate", "height_loaded_mm"};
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
                                              double boxWidth_m, double gap) {
  const double w = k.plateWidth_mm * units::mm, h = k.plateHeight_mm * units::mm;
  const double halfY = 0.5 * boxWidth_m;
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

namespace {

// The row of plates, made when they are laid.
using Row = std::shared_ptr<std::optional<control::KneadingRow>>;

// The plates laid on the packing and seated: until the wheel starts after seat_time_s every
// plate is pushed by the seating load (at least its weight), so each comes down onto the
// particles under it.
Stage seat(const KneadingDefinition& kneading, double boxWidth_m, io::RunOutput& output,
           const Row& row) {
  auto start = std::make_shared<double>(0.0);
  Stage stage;
  stage.name = "seat";
  stage.output = &output;
  stage.begin = [=, &kneading](Simulation& sim) {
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
    parameters.wheel.startTime_s = scene.time + kneading.seatTime_s;
    *start = parameters.wheel.startTime_s;
    row->emplace(layPlates(scene, kneading, boxWidth_m, gap), parameters);
    sim.addWallDriver(**row);
  };
  auto seated = [=](const Scene& scene) {
    StepVerdict v;
    if (scene.time >= *start) v.stop = "seated";
    return v;
  };
  stage.open = seated;
  stage.clock = seated;
  stage.persist = [=](StateArchive& archive) {
    archive.value(*start);
    bool laid = row->has_value();
    archive.value(laid);
    if (archive.loading() && laid && !row->has_value())
      row->emplace(std::vector<control::KneadingPlate>{}, control::KneadingRowParameters{});
    if (archive.loading() && !laid) row->reset();
    if (laid) (**row).persist(archive);
  };
  stage.resume = [=](Simulation& sim) {
    if (row->has_value()) sim.addWallDriver(**row);
  };
  stage.end = [=, &kneading, &output](Simulation&, const std::string&) {
    output.log().print(
        "kneading: {} plates of {:.2f} mm seated for {:.3g} s; wheel load {:.1f} N ({:.1f} kPa), "
        "{:.3g} s per cycle",
        (**row).plateCount(), kneading.plateWidth_mm, kneading.seatTime_s, kneading.wheelLoad_N,
        kneading.platePressure_kPa, kneading.cyclePeriod_s);
  };
  return stage;
}

// What a pass's row is measured from since the last row.
// Each plate's height is also taken when the wheel is over it (`loaded`, its last step under the
// wheel): how deep the wheel load pushes a plate into the mix. The row's height is the plates'
// mean height of the instant, the unloaded surface but for the one plate under the wheel: a
// plate under load sinks into the mix and the mix recovers much of it once the wheel has gone
// (docs/validation/kneading.md, "The plates' speed").
struct PassMeasures {
  double volume = 0.0, loadSum = 0.0;
  std::uint64_t samples = 0;
  int done = 0, plate = 0;
  std::vector<double> loaded;  // each plate's height when the wheel was last over it (m)
  void persist(StateArchive& archive) {
    archive.value(volume);
    archive.value(loadSum);
    archive.value(samples);
    archive.value(done);
    archive.value(plate);
    archive.array(loaded);
  }
};

Stage knead(const KneadingDefinition& kneading, const SpecimenFrame& frame, io::RunOutput& output,
            const Row& row) {
  auto m = std::make_shared<PassMeasures>();
  Stage stage;
  stage.name = "knead";
  stage.output = &output;
  stage.begin = [=](Simulation& sim) {
    m->volume = solidVolume_m3(sim.scene());
    m->loaded.resize(static_cast<std::size_t>((**row).plateCount()));
    for (int i = 0; i < (**row).plateCount(); ++i) {
      m->loaded[static_cast<std::size_t>(i)] = (**row).height_m(sim.scene(), i);  // all seated
    }
  };
  stage.persist = [=](StateArchive& archive) { m->persist(archive); };
  stage.open = [](const Scene&) { return StepVerdict{true, false, true, 0.0, ""}; };
  stage.beforeStep = [=](const Scene& scene) {
    m->plate = (**row).parameters().wheel.plateUnderWheel(scene.time);
  };
  stage.afterStep = [=](const Scene& scene) {
    m->loadSum += (**row).load_N(scene, m->plate);
    ++m->samples;
    m->loaded[static_cast<std::size_t>(m->plate)] = (**row).height_m(scene, m->plate);
  };
  stage.clock = [=, &kneading](const Scene& scene) {
    const int now = (**row).parameters().wheel.pass(scene.time + 1e-9 * kneading.cyclePeriod_s);
    const bool low = kneading.stopHeight_mm > 0.0 &&
                     units::toMm((**row).height_m(scene, m->plate)) <= kneading.stopHeight_mm;
    StepVerdict v;
    if (now <= m->done && !low) return v;
    m->done = now;
    v.record = true;
    v.cycle = now;
    v.stop = low ? "height" : m->done >= kneading.passes ? "passes" : "";
    return v;
  };
  // The mean height of the plates' bottom faces now, with the lowest and the highest.
  auto heights = [row](const Scene& scene) {
    double sum = 0.0, lo = 1e300, hi = -1e300;
    for (int i = 0; i < (**row).plateCount(); ++i) {
      const double z = (**row).height_m(scene, i);
      sum += z;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    return std::array<double, 3>{sum / (**row).plateCount(), lo, hi};
  };
  // The mean of the plates' heights at their last step under the wheel.
  auto heightLoaded = [m]() {
    double sum = 0.0;
    for (const double z : m->loaded) sum += z;
    return sum / static_cast<double>(m->loaded.size());
  };
  stage.height_m = [heights](const Scene& scene) { return heights(scene)[0]; };
  stage.row = [=, &kneading](Simulation& sim, double cycle) {
    const Scene& scene = sim.scene();
    const std::array<double, 3> h = heights(scene);
    const double voids = airVoidsPct(m->volume, frame.area_m2, h[0], frame.ratios);
    const double load = m->samples > 0 ? m->loadSum / static_cast<double>(m->samples) : 0.0;
    return curveRow(scene, cycle, h[0], voids, load / kneading.plateArea_m2(), sim.kineticEnergy(),
                    {units::toMm(h[1]), units::toMm(h[2]), load,
                     static_cast<double>((**row).parameters().wheel.plateUnderWheel(scene.time)),
                     units::toMm(heightLoaded())});
  };
  stage.recorded = [=, &output](Simulation&, const io::CurveRow& r) {
    output.log().print(
        "pass {}: height {:.3f} mm (plates {:.3f} to {:.3f}), air voids {:.3f} %, wheel {:.1f} N "
        "({:.1f} kPa)",
        static_cast<int>(r.cycle), r.height_mm, r.extra[0], r.extra[1], r.air_voids_pct, r.extra[2],
        r.pressure_kPa);
    m->loadSum = 0.0;
    m->samples = 0;
    return std::string();
  };
  stage.progress = [&kneading](const Scene&, double cycle) { return cycle / kneading.passes; };
  return stage;
}

}  // namespace

std::vector<Stage> kneadingStages(const KneadingDefinition& kneading, const SpecimenFrame& frame,
                                  double boxWidth_m, io::RunOutput& output) {
  auto row = std::make_shared<std::optional<control::KneadingRow>>();
  std::vector<Stage> stages;
  stages.push_back(seat(kneading, boxWidth_m, output, row));
  stages.push_back(knead(kneading, frame, output, row));
  return stages;
}

// `hmadem run` for protocol "kneading": the compaction runner with these stages in a box mold,
// and summary.json's kneading keys: the wheel settings and the plates' spread at the end.
int runKneading(io::ScenarioReader& reader, const RunOptions& options) {
  const specimen::SceneDefinition definition = specimen::readSceneDefinition(reader);
  const SettleDefinition settle = readSettle(reader);
  const KneadingDefinition kneading = readKneading(reader, definition);
  reader.finish();  // every key checked before any work starts
  const SpecimenFrame frame = specimenFrame(definition);
  const double passTime = 0.5 * kneading.cyclePeriod_s;

  CompactionProtocol protocol;
  protocol.name = "kneading";
  protocol.curveColumns = kneadingCurveColumns();
  protocol.massScale = kneading.massScale;
  protocol.cycleWord = "passes";
  protocol.description = fmt::format(
      "kneading: box {:.0f} x {:.0f} mm, {} plates, wheel {:.1f} N = {:.1f} kPa, speed setting "
      "{} ({:.3g} s per cycle), {} passes, mass scale {:.4g}",
      definition.mold.length_mm, definition.mold.width_mm, kneading.plates, kneading.wheelLoad_N,
      kneading.platePressure_kPa, kneading.speedSetting, kneading.cyclePeriod_s, kneading.passes,
      kneading.massScale);
  protocol.plan = [&](double dt) {
    return io::StagePlan{
        "kneading", std::ceil(kneading.passes * passTime / dt), kneading.stopHeight_mm > 0.0,
        fmt::format("kneading.passes {} x {:g} s / dt {:.3g} s", kneading.passes, passTime, dt)};
  };
  protocol.stepNote = [&](double dt) {
    return fmt::format(" ({:.0f} steps per pass)", passTime / dt);
  };
  protocol.stages = [&](Simulation&, io::RunOutput& output) {
    return kneadingStages(kneading, frame, definition.mold.width_mm * units::mm, output);
  };
  protocol.summarize = [&](nlohmann::json& json, const StagesOutcome& outcome) {
    const bool rows = !outcome.end.extra.empty();
    json["final"]["height_min_mm"] = rows ? outcome.end.extra[0] : 0.0;
    json["final"]["height_max_mm"] = rows ? outcome.end.extra[1] : 0.0;
    json["start"] = startJson(outcome);
    json["kneading"] = {{"speed_setting", kneading.speedSetting},
                        {"cycle_period_s", kneading.cyclePeriod_s},
                        {"plates", kneading.plates},
                        {"plate_width_mm", kneading.plateWidth_mm},
                        {"wheel_load_N", kneading.wheelLoad_N},
                        {"plate_pressure_kPa", kneading.platePressure_kPa},
                        {"plate_mass_kg", kneading.plateMass_kg},
                        {"plate_weight", kneading.plateWeight},
                        {"seat_pressure_kPa", kneading.seatPressure_kPa},
                        {"servo_gain", kneading.servoGain},
                        {"servo_max_speed_mm_s", kneading.servoMaxSpeed_mm_s},
                        {"passes", kneading.passes},
                        {"plate_sides", kneading.plateSides}};
  };
  return runCompaction(definition, settle, options, protocol);
}

}  // namespace hmadem::protocol
