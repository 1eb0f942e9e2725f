#pragma once
// Settling under gravity until the packing is at rest. The criterion: the kinetic energy has
// fallen below `kineticEnergyRatio` × E_ref, where E_ref = N·m̄·g·d̄ is the energy that lifts every
// particle by one mean diameter (a scale-free measure of "nothing moves any more"), after at
// least `minTime_s`. A run that reaches `maxTime_s` first stops with a warning in log.txt.
//
// Optionally also at rest by height (`restHeightChange_mm` > 0): once the top of the packing has
// moved by less than that over a window of `restWindow_s` (windows one after another from the
// start, after `minTime_s`). A poured packing reaches its height long before its kinetic energy
// has died away (the kneading example: within 0.1 mm from 0.5 s on, while its kinetic energy took
// the rest of the 3 s limit: bench/RESULTS.md), and the compaction starts from that height.
//
// `massScale` S > 1 settles with S times heavier particles: inertia and weight both × S. The free
// fall is unchanged (g stays g), the contacts are in effect S times softer against the weight
// (overlaps S times larger), and the stable time step is √S times longer, so the pour costs √S
// times fewer steps. Scaling the inertia alone would not help: the particles would fall √S times
// more slowly at a √S times longer step (motion/density_scaling.hpp, heavierParticles). Settling
// only makes the loose packing the compaction starts from; the stage restores the scene's
// gravity, mass scale and time step when it ends.

#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/protocol/specimen_state.hpp"
#include "hmadem/protocol/stage.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {

struct SettleDefinition {
  double maxTime_s = 3.0;
  double minTime_s = 0.1;
  double kineticEnergyRatio = 1e-6;
  double recordInterval_s = 0.01;
  double snapshotInterval_s = 0.0;   // 0: a snapshot at the start and at the end only
  double massScale = 1.0;            // inertia and weight × S while settling (see above)
  double restHeightChange_mm = 0.0;  // 0: off (the kinetic-energy criterion only)
  double restWindow_s = 0.1;
};

SettleDefinition readSettle(io::ScenarioReader& reader);

struct SettleResult {
  bool settled = false;
  bool byHeight = false;  // at rest by the height rule, not by the kinetic energy
  double time_s = 0.0;
  double kineticEnergyRatio = 0.0;  // KE / E_ref at the end
  double height_m = 0.0;
};

struct SpecimenFrame {
  double area_m2 = 0.0;
  double bottom_m = 0.0;
  mix::VolumeRatios ratios;
  std::size_t bottomWall = 0;  // the wall whose vertical load is reported as pressure
};

// The eq. 4-1 frame of the specimen in the scenario's mold: cross-section, bottom wall 0, ratios.
SpecimenFrame specimenFrame(const specimen::SceneDefinition& definition);

// The settle stage: a row every record interval (cycle 0), snapshots at the start and every
// snapshot interval between rows; it ends at rest or at the time limit, filling `result`.
Stage settleStage(const SettleDefinition& definition, const SpecimenFrame& frame,
                  io::RunOutput& output, SettleResult& result);

}  // namespace hmadem::protocol
