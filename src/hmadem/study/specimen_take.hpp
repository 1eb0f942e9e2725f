#pragma once
// Where a study takes each specimen from its run (chapter 7 of the founding document: "the
// virtual digital specimen with any specific air voids can be obtained by taking the output of
// the simulation data at specific time steps"; all its specimens are at about 5 % air voids).
// hmadem takes the snapshot whose air voids, computed exactly from the particles
// (analysis/air_void_distribution.hpp) at the height recorded with the snapshot, is nearest to
// the target; or the last snapshot (the end of the run). The base scenario chooses the snapshots
// (`sgc.snapshot_gyrations`): a snapshot every gyration or two makes the choice fine.

#include <nlohmann/json.hpp>
#include <string>

#include "hmadem/analysis/air_void_distribution.hpp"
#include "hmadem/study/study_plan.hpp"

namespace hmadem::study {

struct TakenSpecimen {
  int snapshot = 0;    // index in snapshots/index.csv
  double cycle = 0.0;  // gyration (or the protocol's cycle) of the snapshot
  double height_mm = 0.0;
  double target_air_voids_pct = 0.0;
  bool target_bracketed = false;   // some snapshots lie above the target and some below it
  double min_air_voids_pct = 0.0;  // over the snapshots
  double max_air_voids_pct = 0.0;
  analysis::AirVoidDistribution voids;
};

// Reads the run folder and chooses the snapshot as the plan says. Throws InputError when the run
// folder lacks what is needed (summary.json's specimen object, snapshots/index.csv).
TakenSpecimen takeSpecimen(const std::string& runDir, const StudyPlan& plan);

// voids.json of the study's specimen folder: the keys of `hmadem voids` (air_voids_pct,
// vertical_pct, lateral_pct, hi_vertical, hi_lateral) and where the specimen was taken.
nlohmann::json takenJson(const TakenSpecimen& taken, const StudyPlan& plan);

}  // namespace hmadem::study
