#pragma once
// The Superpave gyratory compaction protocol (chapter 4 of the founding document), after the
// specimen has settled in the mold: place the top platen just above the packing, load it by servo
// to the pressure, then gyrate, one curve.csv row per gyration, until N gyrations or a height.
//
// Scene layout it expects (buildScene with a cylinder mold): walls[0] the bottom platen (plane
// z = 0), walls[1] the mold. It adds walls[2], the top platen.

#include <optional>

#include "hmadem/engine/simulation.hpp"
#include "hmadem/io/run_output.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/sgc_definition.hpp"
#include "hmadem/protocol/specimen_state.hpp"

namespace hmadem::protocol {

inline constexpr std::size_t kBottomPlaten = 0;
inline constexpr std::size_t kMold = 1;
inline constexpr std::size_t kTopPlaten = 2;

// One gyration's record: what curve.csv holds and summary.json reports.
struct GyrationState {
  int gyration = 0;
  double time_s = 0.0;
  double height_mm = 0.0;
  double air_voids_pct = 0.0;            // eq. 4-1 from the height, as SGC software does
  double air_voids_particles_pct = 0.0;  // eq. 4-1 from particle volumes in the specimen
  double pressure_kPa = 0.0;             // mean over the gyration
  double inertial_number = 0.0;
  double kinetic_to_work = 0.0;  // kinetic energy / work of the walls during the gyration
};

struct SgcResult {
  std::vector<GyrationState> curve;  // gyration 0 (after preload) first
  bool preloaded = false;
  double preload_time_s = 0.0;
  double maxInertialNumber = 0.0;
  double maxKineticToWork = 0.0;
  int quasiStaticWarnings = 0;
  std::string stopReason;
};

struct SgcFrame {
  VoidsRatios ratios;
  double area_m2 = 0.0;
  double radius_m = 0.0;
  double meanDiameter_m = 0.0;
  double density_kg_m3 = 0.0;
};

// The curve.csv columns SGC adds to the contract columns.
std::vector<std::string> sgcCurveColumns();

// Places the top platen, preloads and gyrates. Writes rows and snapshots to `output`.
SgcResult compactSgc(Simulation& sim, const SgcDefinition& sgc, const SgcFrame& frame,
                     io::RunOutput& output);

// `hmadem run` for protocol "sgc" (settle, then compactSgc), writes summary.json.
int runSgc(io::ScenarioReader& reader, const RunOptions& options);

}  // namespace hmadem::protocol
