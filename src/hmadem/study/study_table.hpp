#pragma once
// study.csv: one row per specimen (docs/formats/outputs.md): its row, replicate and seed, each
// factor's level and code, where it was taken, its air voids and heterogeneity indices, and its
// vertical and lateral profiles.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hmadem/study/study_plan.hpp"

namespace hmadem::study {

struct StudyRow {
  const SpecimenSpec* spec = nullptr;
  std::string status;                     // "done", or "failed" / "missing"
  std::optional<nlohmann::json> voids;    // the specimen's voids.json
  std::optional<nlohmann::json> summary;  // its summary.json
};

std::string studyCsv(const StudyPlan& plan, const std::vector<StudyRow>& rows);

}  // namespace hmadem::study
