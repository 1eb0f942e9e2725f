// `hmadem run` for protocol "sgc": the compaction runner with the SGC's stages (sgcStages) at the
// mass scale the SGC chooses, and summary.json's SGC keys: the values at N_ini, N_des and N_max
// and the quasi-static checks.

#include <fmt/core.h>

#include <cmath>

#include "hmadem/core/units.hpp"
#include "hmadem/protocol/compaction_run.hpp"
#include "hmadem/protocol/run_report.hpp"
#include "hmadem/protocol/sgc_protocol.hpp"

namespace hmadem::protocol {
namespace {

// The row of gyration n, or null when the run stopped before it.
nlohmann::json atGyration(const std::vector<io::CurveRow>& rows, int n) {
  for (const io::CurveRow& row : rows) {
    if (static_cast<int>(std::floor(row.cycle + 1e-9)) != n) continue;
    return {{"cycle", n},
            {"height_mm", row.height_mm},
            {"air_voids_pct", row.air_voids_pct},
            {"gmm_pct", 100.0 - row.air_voids_pct},
            {"air_voids_particles_pct", row.extra[0]},
            {"pressure_kPa", row.pressure_kPa},
            {"inertial_number", row.extra[1]},
            {"kinetic_to_work", row.extra[2]}};
  }
  return nullptr;
}

// Mean of the gyrations' mean platen pressures (kPa; rows with N >= 1, 0 without any): what the
// servo or the ram held against the target.
double meanGyrationPressure_kPa(const std::vector<io::CurveRow>& rows) {
  double sum = 0.0;
  int n = 0;
  for (const io::CurveRow& row : rows) {
    if (row.cycle < 1.0) continue;
    sum += row.pressure_kPa;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

const char* kinematicsName(const SgcDefinition& sgc) {
  return sgc.gyration.kinematics == control::GyrationKinematics::Real ? "real" : "seed";
}

}  // namespace

int runSgc(io::ScenarioReader& reader, const RunOptions& options) {
  const specimen::SceneDefinition definition = specimen::readSceneDefinition(reader);
  const SettleDefinition settle = readSettle(reader);
  SgcDefinition sgc = readSgc(reader, definition);
  reader.finish();  // every key checked before any work starts
  // The compaction's scale: [engine] inertial_mass_scale, or the one of the target inertial number.
  const double scale = sgc.explicitMassScale ? definition.engine.inertialMassScale
                                             : automaticMassScale(sgc, definition);
  if (!sgc.explicitStrainRate) {
    sgc.servo.maxStrainRate_1_s = quasiStaticStrainRate(sgc, definition, scale);
  }
  SgcFrame frame;
  frame.ratios = definition.mix.ratios;
  frame.area_m2 = definition.mold.crossSection_m2();
  frame.radius_m = 0.5 * definition.mold.diameter_mm * units::mm;
  frame.meanDiameter_m = meanDiameter(definition.particles);
  frame.density_kg_m3 = definition.particles.density_kg_m3;
  SgcTally tally;

  CompactionProtocol protocol;
  protocol.name = "sgc";
  protocol.curveColumns = sgcCurveColumns();
  protocol.massScale = scale;
  protocol.cycleWord = "gyrations";
  protocol.description = fmt::format(
      "sgc: {} mass scale {:.4g}, platen strain rate at most {:.3g} 1/s, angle {:.3g} deg, {:.3g} "
      "gyr/min, {} kinematics, {}",
      sgc.explicitMassScale ? "explicit" : "automatic", scale, sgc.servo.maxStrainRate_1_s,
      sgc.gyration.angle_deg, sgc.gyration.speed_rpm, kinematicsName(sgc),
      masticPoresLogPhrase(definition.mix.pores));
  protocol.plan = [&](double dt) {
    const double period = sgc.gyration.period_s();
    return io::StagePlan{
        "sgc", std::ceil(sgc.gyrations * period / dt), sgc.stopHeight_mm > 0.0,
        fmt::format("sgc.gyrations {} x {:g} s / dt {:.3g} s", sgc.gyrations, period, dt)};
  };
  protocol.stages = [&](Simulation& sim, io::RunOutput& output) {
    // The mastic fills the pores between these stones (eq. 4-1's V_CA).
    if (definition.mix.pores) sgc.servo.pores.coarseVolume_m3 = solidVolume_m3(sim.scene());
    return sgcStages(sgc, frame, output, tally);
  };
  protocol.summarize = [&](nlohmann::json& json, const StagesOutcome& outcome) {
    json["final"]["air_voids_particles_pct"] =
        outcome.end.extra.empty() ? 0.0 : outcome.end.extra[0];
    json["n_ini"] = atGyration(outcome.rows, sgc.nIni);
    json["n_des"] = atGyration(outcome.rows, sgc.nDes);
    json["n_max"] = atGyration(outcome.rows, sgc.nMax);
    json["sgc"] = {{"angle_deg", sgc.gyration.angle_deg},
                   {"speed_rpm", sgc.gyration.speed_rpm},
                   {"pressure_kPa", sgc.servo.pressure_kPa},
                   {"servo_max_strain_rate_1_s", sgc.servo.maxStrainRate_1_s},
                   {"kinematics", kinematicsName(sgc)},
                   {"gyrations", sgc.gyrations},
                   {"n_ini", sgc.nIni},
                   {"n_des", sgc.nDes},
                   {"n_max", sgc.nMax},
                   {"preloaded", tally.preload.reached},
                   {"preload_time_s", tally.preload.time_s},
                   {"platen", sgc.ram ? "ram" : "servo"},
                   {"mean_pressure_kPa", meanGyrationPressure_kPa(outcome.rows)}};
    if (sgc.ram) json["sgc"]["ram_mass_kg"] = sgc.ramMass_kg;
    json["mastic_pores"] = masticPoresJson(definition.mix.pores, tally.maxPorePressure_Pa);
    json["quasi_static"] = {{"inertial_mass_scale", json["inertial_mass_scale"]},
                            {"mass_scale_source", sgc.explicitMassScale ? "explicit" : "automatic"},
                            {"target_inertial_number", sgc.targetInertialNumber},
                            {"max_inertial_number", tally.maxInertialNumber},
                            {"max_kinetic_to_work", tally.maxKineticToWork},
                            {"warnings", tally.quasiStaticWarnings},
                            {"passed", tally.quasiStaticWarnings == 0}};
  };
  return runCompaction(definition, settle, options, protocol);
}

}  // namespace hmadem::protocol
