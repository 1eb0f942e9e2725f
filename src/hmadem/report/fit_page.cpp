#include "hmadem/report/fit_page.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "hmadem/io/summary_json.hpp"
#include "hmadem/report/json_text.hpp"

namespace hmadem::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A parameter table: value and standard error (or "not available").
void addParameters(HtmlPage& page, const json& object, const std::vector<std::string>& keys) {
  const json errors = object.value("standard_errors", json::object());
  const bool available = object.value("standard_errors_available", false);
  std::vector<std::vector<std::string>> rows;
  for (const auto& key : keys) {
    rows.push_back({key, formatNumber(numberAt(object, key)),
                    available ? formatNumber(numberAt(errors, key), 3) : "not available"});
  }
  page.table({"parameter", "value", "standard error"}, rows);
}

// fit.svg names its clip path "plot"; inline it under an id of this page.
std::string withClipId(std::string svg, const std::string& id) {
  for (const std::string from : {"id=\"plot\"", "url(#plot)"}) {
    const std::string to = from[0] == 'i' ? "id=\"" + id + "\"" : "url(#" + id + ")";
    for (auto at = svg.find(from); at != std::string::npos; at = svg.find(from, at + to.size())) {
      svg.replace(at, from.size(), to);
    }
  }
  return svg;
}

}  // namespace

void addFitSections(HtmlPage& page, const fs::path& fitDir) {
  const json fit = io::readJsonFile((fitDir / "fit.json").string());
  page.heading("Burgers parameters from dynamic modulus data");
  page.keyValues(
      {{"data", formatValue(fit.value("input", json()))},
       {"target temperature (°C)", formatValue(fit.value("target_temperature_C", json()))},
       {"frequency window (Hz)", formatValue(fit.value("frequency_window_Hz", json()))}});
  for (const auto& warning : fit.value("warnings", json::array()))
    page.warning(formatValue(warning));
  const json burgers = fit.value("burgers", json::object());
  addParameters(page, burgers, {"E1_MPa", "eta1_MPa_s", "E2_MPa", "eta2_MPa_s"});
  page.keyValues({{"relaxation time (s)", formatNumber(numberAt(burgers, "relaxation_time_s"))},
                  {"retardation time (s)", formatNumber(numberAt(burgers, "retardation_time_s"))},
                  {"R² of the Burgers fit", formatNumber(numberAt(burgers, "r_squared"), 5)}});
  const json master = fit.value("master_curve", json::object());
  page.subheading("Sigmoidal master curve (eq. 3.23)");
  page.paragraph(master.value("form", ""));
  addParameters(page, master, {"delta", "alpha", "beta", "gamma"});
  if (master.contains("shift")) page.keyValues(flatten(master["shift"], "shift"));
  if (fs::exists(fitDir / "fit.svg")) {
    std::ifstream in(fitDir / "fit.svg");
    page.figure(
        withClipId(std::string(std::istreambuf_iterator<char>(in), {}), page.nextFigureId()),
        "Measured moduli, the master curve and the Burgers model at the target "
        "temperature (fit.svg).");
  }
}

}  // namespace hmadem::report
