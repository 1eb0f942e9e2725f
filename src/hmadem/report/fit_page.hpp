#pragma once
// The report of a `hmadem fit-burgers` folder: the Burgers parameters with their standard
// errors, the master curve, the fit's warnings and its figure.

#include <filesystem>

#include "hmadem/report/html_page.hpp"

namespace hmadem::report {

void addFitSections(HtmlPage& page, const std::filesystem::path& fitDir);

}  // namespace hmadem::report
