#pragma once
// The report of one run folder (`hmadem run`, any protocol): what ran and how it ended, the
// results at N_ini/N_des/N_max as SGC software prints them, the compaction curve beside a
// laboratory curve, the traces and quasi-static monitors, the settle, pictures of the specimen,
// its air voids in layers and rings when voids.json is there, and the settings.

#include <filesystem>

#include "hmadem/io/lab_curve.hpp"
#include "hmadem/report/html_page.hpp"

namespace hmadem::report {

void addRunSections(HtmlPage& page, const std::filesystem::path& runDir, const io::LabCurve* lab);

}  // namespace hmadem::report
