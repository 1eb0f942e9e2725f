#pragma once
// The report of a study folder (`hmadem study`): the plan, the factor table of every specimen,
// the air-void profiles averaged per factor level, and the correlation of each factor with the
// heterogeneity indices beside the founding document's (tables 7.2–7.6).

#include <filesystem>

#include "hmadem/report/html_page.hpp"

namespace hmadem::report {

void addStudySections(HtmlPage& page, const std::filesystem::path& studyDir);

}  // namespace hmadem::report
