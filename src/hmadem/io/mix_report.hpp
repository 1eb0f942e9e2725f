#pragma once
// The report of `hmadem mix`, as one JSON object (`--json` prints it; the text report is drawn
// from it): design and specific gravities, the reader's notes, gradation, Bailey ratios, AASHTO
// M 323 nominal size and criteria, eq. 4-1 volume ratios, the specimen and the cut-off study.

#include <nlohmann/json.hpp>

#include <string>

#include "hmadem/mix/mix_file.hpp"

namespace hmadem::io {

nlohmann::json mixReport(const mix::Mix& mix, const std::string& file);

// The text report `hmadem mix` prints without --json, drawn from mixReport's object.
void printMixReport(const nlohmann::json& report);

}  // namespace hmadem::io
