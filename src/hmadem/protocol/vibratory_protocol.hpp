#pragma once
// The asphalt vibratory compaction protocol (chapter 5 of the founding document), after the
// specimen has settled in the mold: place the compaction head just above the packing, bring it to
// the static pressure by servo (the head coming down), then let it go as a ForcedPlate under
// F(t) = F_static + F_vib sin(2πft), one curve.csv row per `record_cycles` vibration cycles, until
// a time or a height.
//
// Scene layout it expects (buildScene): a cylinder mold (walls[0] the bottom plane, walls[1] the
// mold) or a box (walls[0]). It adds the head, an infinite plane facing down, as the last wall.

#include <string>
#include <vector>

#include "hmadem/protocol/compaction_measures.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/stage.hpp"
#include "hmadem/protocol/vibratory_definition.hpp"

namespace hmadem::protocol {

std::vector<std::string> vibratoryCurveColumns();

// The stages after the settle: the head placed just above the packing and seated by servo at the
// static pressure ("preload"), then the force function ("vibrate"), one row per record_cycles
// vibration cycles, until the time or the stop height.
std::vector<Stage> vibratoryStages(const VibratoryDefinition& vibratory, const SpecimenFrame& frame,
                                   io::RunOutput& output, PreloadResult& preload, std::size_t head);

// `hmadem run` for protocol "vibratory" (settle, then vibratoryStages), writes summary.json.
int runVibratory(io::ScenarioReader& reader, const RunOptions& options);

}  // namespace hmadem::protocol
