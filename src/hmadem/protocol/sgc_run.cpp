// `hmadem run` for protocol "sgc": scene from the scenario, settle under gravity (its own curve in
// settle/), then compactSgc, then summary.json with the contract keys, the values at N_ini, N_des
// and N_max, the quasi-static checks and the `specimen` object `hmadem voids` reads.

#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "hmadem/core/error.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/motion/time_step.hpp"
#include "hmadem/protocol/run_report.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/sgc_protocol.hpp"

namespace hmadem::protocol {
namespace {

nlohmann::json stateJson(const GyrationState& s) {
  return {{"cycle", s.gyration},
          {"height_mm", s.height_mm},
          {"air_voids_pct", s.air_voids_pct},
          {"gmm_pct", 100.0 - s.air_voids_pct},
          {"air_voids_particles_pct", s.air_voids_particles_pct},
          {"pressure_kPa", s.pressure_kPa},
          {"inertial_number", s.inertial_number},
          {"kinetic_to_work", s.kinetic_to_work}};
}

// The row of gyration n, or null when the run stopped before it.
nlohmann::json atGyration(const SgcResult& result, int n) {
  for (const GyrationState& s : result.curve) {
    if (s.gyration == n) return stateJson(s);
  }
  return nullptr;
}

}  // namespace

int runSgc(io::ScenarioReader& reader, const RunOptions& options) {
  SceneDefinition definition = readSceneDefinition(reader);
  const SettleDefinition settleDefinition = readSettle(reader);
  SgcDefinition sgc = readSgc(reader, definition);
  reader.finish();  // every key checked before any work starts
  const double compactionScale = sgc.explicitMassScale ? definition.engine.inertialMassScale
                                                       : automaticMassScale(sgc, definition);
  definition.engine.inertialMassScale = 1.0;  // the settle stage scales on its own
  if (!sgc.explicitStrainRate) {
    sgc.servo.maxStrainRate_1_s = quasiStaticStrainRate(sgc, definition, compactionScale);
  }

  CompactionOutputs outputs(options, sgcCurveColumns(), "sgc", definition);
  io::RunOutput& output = outputs.output;
  io::RunOutput& settleOutput = outputs.settle;
  output.log().print(
      "sgc: {} mass scale {:.4g}, platen strain rate at most {:.3g} 1/s, angle {:.3g} deg, {:.3g} "
      "gyr/min, {} kinematics",
      sgc.explicitMassScale ? "explicit" : "automatic", compactionScale,
      sgc.servo.maxStrainRate_1_s, sgc.gyration.angle_deg, sgc.gyration.speed_rpm,
      sgc.gyration.kinematics == control::GyrationKinematics::Real ? "real" : "seed");
  Simulation sim(buildScene(definition), neighbourSettings(definition.engine));
  outputs.useMix(definition);
  {
    const double dt = compactionTimeStep(sim, definition, compactionScale);
    const double period = sgc.gyration.period_s();
    outputs.announcePlan(runPlan(
        sim, settleDefinition,
        {"sgc", std::ceil(sgc.gyrations * period / dt), sgc.stopHeight_mm > 0.0,
         fmt::format("sgc.gyrations {} x {:g} s / dt {:.3g} s", sgc.gyrations, period, dt)}));
  }
  SpecimenFrame frame;
  frame.area_m2 = definition.mold.crossSection_m2();
  frame.bottomWall = kBottomPlaten;
  frame.ratios = {definition.mix.fineToCoarse, definition.mix.binderToCoarse};
  SgcFrame sgcFrame;
  sgcFrame.ratios = frame.ratios;
  sgcFrame.area_m2 = frame.area_m2;
  sgcFrame.radius_m = 0.5 * definition.mold.diameter_mm * units::mm;
  sgcFrame.meanDiameter_m = meanDiameter(definition.particles);
  sgcFrame.density_kg_m3 = definition.particles.density_kg_m3;

  const auto start = std::chrono::steady_clock::now();
  nlohmann::json extra = nlohmann::json::object();
  int code = 0;
  SettleResult settled{false, 0.0, 0.0, 0.0};
  SgcResult result;
  try {
    settled = settle(sim, settleDefinition, frame, settleOutput);
    Scene& scene = sim.scene();
    scene.inertialMassScale = compactionScale;
    scene.dt = definition.engine.timeStep_s > 0.0
                   ? definition.engine.timeStep_s
                   : criticalTimeStep(scene, definition.engine.timeStepSafety);
    output.log().print("sgc: settled in {:.3g} s; compaction with mass scale {:.4g}, dt = {:.4g} s",
                       settled.time_s, compactionScale, scene.dt);
    result = compactSgc(sim, sgc, sgcFrame, output);
  } catch (const InstabilityError& e) {
    code = reportInstability(e, output, extra);
  }
  const Scene& scene = sim.scene();
  const GyrationState last = result.curve.empty() ? GyrationState{} : result.curve.back();
  output.snapshot(scene, last.gyration, last.height_mm);
  output.writeSpecimen(scene);
  output.progress().finish();

  const CompactionEnd end{"sgc",
                          static_cast<double>(last.gyration),
                          last.height_mm,
                          last.air_voids_pct,
                          last.pressure_kPa,
                          result.stopReason};
  nlohmann::json json = compactionSummary(sim, definition, end, settled, start, extra);
  json["final"]["air_voids_particles_pct"] = last.air_voids_particles_pct;
  json["n_ini"] = atGyration(result, sgc.nIni);
  json["n_des"] = atGyration(result, sgc.nDes);
  json["n_max"] = atGyration(result, sgc.nMax);
  json["sgc"] = {{"angle_deg", sgc.gyration.angle_deg},
                 {"speed_rpm", sgc.gyration.speed_rpm},
                 {"pressure_kPa", sgc.servo.pressure_kPa},
                 {"servo_max_strain_rate_1_s", sgc.servo.maxStrainRate_1_s},
                 {"kinematics",
                  sgc.gyration.kinematics == control::GyrationKinematics::Real ? "real" : "seed"},
                 {"gyrations", sgc.gyrations},
                 {"n_ini", sgc.nIni},
                 {"n_des", sgc.nDes},
                 {"n_max", sgc.nMax},
                 {"preloaded", result.preloaded},
                 {"preload_time_s", result.preload_time_s}};
  json["quasi_static"] = {{"inertial_mass_scale", scene.inertialMassScale},
                          {"mass_scale_source", sgc.explicitMassScale ? "explicit" : "automatic"},
                          {"target_inertial_number", sgc.targetInertialNumber},
                          {"max_inertial_number", result.maxInertialNumber},
                          {"max_kinetic_to_work", result.maxKineticToWork},
                          {"warnings", result.quasiStaticWarnings},
                          {"passed", result.quasiStaticWarnings == 0}};
  output.log().print(
      "done: {} steps in {:.3g} s, {} gyrations, height {:.2f} mm, air voids {:.2f} %",
      json["steps"].get<std::int64_t>(), json["wall_seconds"].get<double>(), last.gyration,
      last.height_mm, last.air_voids_pct);
  return finishRun(output, json, options, code);
}

}  // namespace hmadem::protocol
