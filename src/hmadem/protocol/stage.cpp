#include "hmadem/protocol/stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/core/output_error.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/protocol/run_checkpoint.hpp"
#include "hmadem/protocol/run_report.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {
namespace {

// The scene's inertia, weight and Δt, set only here; the guard puts back the scaling it found
// (on an exception too) for a stage that restores it.
class ScalingGuard {
 public:
  ScalingGuard(Scene& scene, StepScaling& current, const Vec3& trueGravity, bool restores,
               const StepScaling& before)
      : scene_(scene),
        current_(current),
        trueGravity_(trueGravity),
        before_(before),
        restores_(restores) {}
  void apply(const StepScaling& s) {
    scene_.inertialMassScale = s.inertialMassScale;
    applySizeDensityScaling(scene_.particles, specimen::stepLaws(scene_), s.size);
    scene_.gravity = trueGravity_ * s.weightScale;
    scene_.dt = s.dt;
    current_ = s;
  }
  const StepScaling& before() const { return before_; }
  ~ScalingGuard() {
    if (restores_) apply(before_);
  }
  ScalingGuard(const ScalingGuard&) = delete;
  ScalingGuard& operator=(const ScalingGuard&) = delete;

 private:
  Scene& scene_;
  StepScaling& current_;
  Vec3 trueGravity_;
  StepScaling before_;
  bool restores_;
};

// One stage from its scaling to its end (or, resumed, from the checkpoint's step); returns its
// stop reason.
std::string runStage(Simulation& sim, Stage& stage, std::size_t index, StepScaling& current,
                     const Vec3& gravity, std::vector<io::CurveRow>& rows,
                     RunCheckpoints& checkpoints, const StagesPoint* resumed) {
  Scene& scene = sim.scene();
  ScalingGuard guard(scene, current, gravity, stage.restoresScaling,
                     resumed ? resumed->before : current);
  if (!resumed && stage.scaling) guard.apply(stage.scaling(current));
  if (!resumed && stage.begin) stage.begin(sim);
  io::RunOutput& output = *stage.output;
  const std::uint64_t startStep = scene.step;
  const auto wallStart = std::chrono::steady_clock::now();
  // Acts on what the clock said; returns the reason the stage ends, or "".
  auto act = [&](const StepVerdict& v) -> std::string {
    std::string stop;
    if (v.record) {
      sim.checkFinite();
      const io::CurveRow row = stage.row(sim, v.cycle);
      output.record(row);
      if (stage.recorded) stop = stage.recorded(sim, row);
      rows.push_back(row);
      if (v.snapshot) output.snapshot(scene, v.cycle, row.height_mm);
      output.showProgress(scene, stage.name.c_str(), stage.progress(scene, v.cycle), v.cycle,
                          row.height_mm, row.air_voids_pct, startStep, wallStart);
    } else {
      if (v.check) sim.checkFinite();
      if (v.snapshot) output.snapshot(scene, v.cycle, units::toMm(stage.height_m(scene)));
    }
    return stop.empty() ? v.stop : stop;
  };
  std::string reason = !resumed && stage.open ? act(stage.open(scene)) : "";
  while (reason.empty()) {
    if (stage.beforeStep) stage.beforeStep(scene);
    sim.step();
    if (stage.afterStep) stage.afterStep(scene);
    reason = act(stage.clock(scene));
    // Here the state is whole between two steps (rows written, measures restarted): where a
    // checkpoint of the run goes (issue 17), while the stage goes on.
    if (reason.empty() && checkpoints.enabled()) {
      checkpoints.between(StagesPoint{index, current, guard.before(), rows});
    }
  }
  if (stage.end) stage.end(sim, reason);
  return reason;
}

// Every output folder the stages write, the run's first, each once.
std::vector<io::RunOutput*> outputsOf(std::vector<Stage>& stages, io::RunOutput& runOutput) {
  std::vector<io::RunOutput*> outputs{&runOutput};
  for (const Stage& stage : stages) {
    if (stage.output && std::find(outputs.begin(), outputs.end(), stage.output) == outputs.end()) {
      outputs.push_back(stage.output);
    }
  }
  return outputs;
}

}  // namespace

io::CurveRow curveRow(const Scene& scene, double cycle, double height_m, double airVoids_pct,
                      double pressure_Pa, double kineticEnergy_J, std::vector<double> extra) {
  return io::CurveRow{scene.time,
                      static_cast<double>(scene.step),
                      cycle,
                      units::toMm(height_m),
                      airVoids_pct,
                      100.0 - airVoids_pct,
                      units::toKPa(pressure_Pa),
                      kineticEnergy_J,
                      std::move(extra)};
}

StagesOutcome runStages(Simulation& sim, std::vector<Stage>& stages, io::RunOutput& runOutput) {
  return runStages(sim, stages, runOutput, CheckpointSettings{});
}

StagesOutcome runStages(Simulation& sim, std::vector<Stage>& stages, io::RunOutput& runOutput,
                        const CheckpointSettings& settings) {
  StagesOutcome outcome;
  Scene& scene = sim.scene();
  StepScaling current{scene.inertialMassScale, 1.0, scene.dt, SizeDensityScaling{}};
  const Vec3 gravity = scene.gravity;
  RunCheckpoints checkpoints(settings, sim, stages, outputsOf(stages, runOutput));
  std::vector<io::CurveRow> rows;
  std::size_t k = 0;
  std::optional<StagesPoint> resumed;
  if (checkpoints.resuming()) {
    resumed = checkpoints.restore();
    k = resumed->stage;
    current = resumed->scaling;
    rows = resumed->rows;
  }
  try {
    for (; k < stages.size(); ++k) {
      const bool resumesHere = resumed && k == resumed->stage;
      if (!resumesHere) rows.clear();
      const std::string reason = runStage(sim, stages[k], k, current, gravity, rows, checkpoints,
                                          resumesHere ? &*resumed : nullptr);
      if (k + 1 == stages.size()) outcome.stopReason = reason;
    }
  } catch (const InstabilityError& e) {
    outcome.code = reportInstability(e, runOutput, outcome.status);
  } catch (const OutputError& e) {
    // A write that failed because the folder went away says so (not "the files are kept").
    const bool lost = e.filesKept() && !runOutput.dir().inPlace();
    const OutputError error = lost ? runOutput.dir().lostError(e.what()) : e;
    // In log.txt too, where it can still be written (a full disk may refuse this line as well);
    // the console gets the message once, from the caller.
    try {
      runOutput.log().setEcho(false);
      runOutput.log().line(std::string("error: ") + error.what());
    } catch (const OutputError&) {
    }
    throw error;
  }
  checkpoints.logTally();
  // The rows of the last stage are the run's; a run that failed before it has none.
  if (k + 1 >= stages.size() && !stages.empty()) outcome.rows = std::move(rows);
  if (!outcome.rows.empty()) outcome.end = outcome.rows.back();
  if (!stages.empty() && stages.back().wholeCycles) {
    outcome.end.cycle = std::floor(outcome.end.cycle + 1e-9);
  }
  runOutput.snapshot(scene, outcome.end.cycle, outcome.end.height_mm);
  runOutput.writeSpecimen(scene);
  runOutput.progress().finish();
  return outcome;
}

}  // namespace hmadem::protocol
