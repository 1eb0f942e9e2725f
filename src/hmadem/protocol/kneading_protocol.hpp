#pragma once
// The APA linear kneading compaction protocol (chapter 6 of the founding document), after the
// specimen has settled in the box: place the row of plates on the packing (each just above the
// particles under it), seat them under a small load, then roll the wheel back and forth over them
// (KneadingRow), one curve.csv row per pass, until a number of passes or a height.
//
// Scene layout it expects (buildScene with a box mold): walls[0] the box. It adds each plate's
// bottom face and, with plate_sides, the side faces between neighbouring plates.

#include <string>
#include <vector>

#include "hmadem/protocol/kneading_definition.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/stage.hpp"

namespace hmadem::protocol {

std::vector<std::string> kneadingCurveColumns();

// The stages after the settle: the plates laid on the packing and seated under a small load
// ("seat"), then the wheel rolled back and forth over them ("knead"), one row per pass, until
// the passes or the stop height.
std::vector<Stage> kneadingStages(const KneadingDefinition& kneading, const SpecimenFrame& frame,
                                  double boxWidth_m, io::RunOutput& output);

// `hmadem run` for protocol "kneading" (settle, then kneadingStages), writes summary.json.
int runKneading(io::ScenarioReader& reader, const RunOptions& options);

}  // namespace hmadem::protocol
