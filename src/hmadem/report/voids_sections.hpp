#pragma once
// The air voids of a virtual specimen in horizontal layers and concentric rings (chapter 7 of
// the founding document), drawn from voids.json as profiles with their heterogeneity indices.

#include <nlohmann/json.hpp>

#include "hmadem/report/html_page.hpp"

namespace hmadem::report {

// Sections for one voids.json (`hmadem voids` or a study's specimen): the totals, the layer
// profile (air voids against height) and the ring profile (against radius).
void addVoidsSections(HtmlPage& page, const nlohmann::json& voids);

// The layer and ring profiles as one SVG each; `id` prefixes their clip paths.
std::string layerProfileSvg(const nlohmann::json& voids, const std::string& id);
std::string ringProfileSvg(const nlohmann::json& voids, const std::string& id);

}  // namespace hmadem::report
