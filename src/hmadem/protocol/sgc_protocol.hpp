#pragma once
// The Superpave gyratory compaction protocol (chapter 4 of the founding document), after the
// specimen has settled in the mold: place the top platen just above the packing, load it by servo
// to the pressure, then gyrate, one curve.csv row per gyration, until N gyrations or a height.
//
// Scene layout it expects (buildScene with a cylinder mold): walls[0] the bottom platen (plane
// z = 0), walls[1] the mold. It adds walls[2], the top platen.

#include "hmadem/protocol/compaction_measures.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/sgc_definition.hpp"
#include "hmadem/protocol/specimen_state.hpp"
#include "hmadem/protocol/stage.hpp"

namespace hmadem::protocol {

inline constexpr std::size_t kBottomPlaten = 0;
inline constexpr std::size_t kMold = 1;
inline constexpr std::size_t kTopPlaten = 2;

// What the gyrations tally for summary.json besides their rows.
struct SgcTally {
  PreloadResult preload;
  double maxInertialNumber = 0.0;
  double maxKineticToWork = 0.0;
  int quasiStaticWarnings = 0;
  double maxPorePressure_Pa = 0.0;  // the mastic's, on the top platen (mix/mastic_pores.hpp)
};

struct SgcFrame {
  mix::VolumeRatios ratios;
  double area_m2 = 0.0;
  double radius_m = 0.0;
  double meanDiameter_m = 0.0;
  double density_kg_m3 = 0.0;
};

// The curve.csv columns SGC adds to the contract columns.
std::vector<std::string> sgcCurveColumns();

// The stages after the settle: the top platen placed just above the packing and loaded by servo
// ("preload"), then the gyrations ("gyrate"), one row per gyration, until N gyrations or the stop
// height. Its rows' extra columns are sgcCurveColumns().
std::vector<Stage> sgcStages(const SgcDefinition& sgc, const SgcFrame& frame, io::RunOutput& output,
                             SgcTally& tally);

// `hmadem run` for protocol "sgc" (settle, then compactSgc), writes summary.json.
int runSgc(io::ScenarioReader& reader, const RunOptions& options);

}  // namespace hmadem::protocol
