#include "hmadem/report/voids_sections.hpp"

#include <fmt/format.h>

#include <cmath>

#include "hmadem/io/svg_plot.hpp"
#include "hmadem/report/json_text.hpp"

namespace hmadem::report {
namespace {

std::vector<double> numbers(const nlohmann::json& voids, const char* key) {
  std::vector<double> values;
  if (!voids.contains(key) || !voids[key].is_array()) return values;
  for (const auto& v : voids[key]) values.push_back(v.is_number() ? v.get<double>() : NAN);
  return values;
}

// Mid-points of consecutive bounds (layer mid-heights, ring mid-radii).
std::vector<double> midpoints(const std::vector<double>& bounds) {
  std::vector<double> mids;
  for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
    mids.push_back(0.5 * (bounds[i] + bounds[i + 1]));
  }
  return mids;
}

std::string titleWithIndex(const char* what, std::optional<double> hi) {
  return fmt::format("{} (HI = {})", what, formatNumber(hi, 3));
}

}  // namespace

std::string layerProfileSvg(const nlohmann::json& voids, const std::string& id) {
  io::SvgChart chart;
  // A profile as a section shows it: height up, air voids across.
  chart.clipId(id)
      .title(titleWithIndex("Air voids in horizontal layers", numberAt(voids, "hi_vertical")))
      .xAxis("air voids (%)")
      .yAxis("height of the layer's middle (mm)")
      .size(560, 480);
  const auto pct = numbers(voids, "vertical_pct");
  const auto mids = midpoints(numbers(voids, "layer_bounds_mm"));
  if (pct.size() == mids.size()) chart.addLine("layers", pct, mids).addPoints("layer", pct, mids);
  return chart.svg();
}

std::string ringProfileSvg(const nlohmann::json& voids, const std::string& id) {
  io::SvgChart chart;
  chart.clipId(id)
      .title(titleWithIndex("Air voids in concentric regions", numberAt(voids, "hi_lateral")))
      .xAxis("middle of the region from the axis (mm)")
      .yAxis("air voids (%)")
      .size(560, 480);
  const auto pct = numbers(voids, "lateral_pct");
  const auto mids = midpoints(numbers(voids, "region_radii_mm"));
  if (pct.size() == mids.size()) chart.addLine("regions", mids, pct).addPoints("region", mids, pct);
  return chart.svg();
}

void addVoidsSections(HtmlPage& page, const nlohmann::json& voids) {
  page.heading("Air voids in layers and regions");
  page.keyValues(
      {{"air voids of the specimen (%)", formatNumber(numberAt(voids, "air_voids_pct"))},
       {"vertical heterogeneity index (eq. 7.1)", formatNumber(numberAt(voids, "hi_vertical"), 3)},
       {"lateral heterogeneity index (eq. 7.1)", formatNumber(numberAt(voids, "hi_lateral"), 3)},
       {"layers", formatNumber(numberAt(voids, "layers"))},
       {"regions of equal area", formatNumber(numberAt(voids, "regions"))},
       {"particles", formatNumber(numberAt(voids, "particles"))}});
  page.figure(layerProfileSvg(voids, page.nextFigureId()),
              "Air voids of each horizontal layer, bottom to top (a laboratory specimen of the "
              "SGC shows higher voids at both ends: the bathtub of chapter 7).");
  page.figure(ringProfileSvg(voids, page.nextFigureId()),
              "Air voids of each concentric region of equal area, axis to mold wall.");
  if (voids.contains("notes") && voids["notes"].is_array()) {
    for (const auto& note : voids["notes"]) page.warning(formatValue(note));
  }
}

}  // namespace hmadem::report
