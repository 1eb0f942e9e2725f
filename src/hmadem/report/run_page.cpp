#include "hmadem/report/run_page.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "hmadem/analysis/compaction_misfit.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/report/curve_charts.hpp"
#include "hmadem/report/json_text.hpp"
#include "hmadem/report/specimen_sections.hpp"
#include "hmadem/report/voids_sections.hpp"

namespace hmadem::report {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Columns of curve.csv every protocol writes (DESIGN.md "Interfaces"); what follows is the
// protocol's own.
const std::vector<std::string> kContractColumns = {
    "time_s",        "step",    "cycle",        "height_mm",
    "air_voids_pct", "gmm_pct", "pressure_kPa", "kinetic_energy_J"};

void addOverview(HtmlPage& page, const json& summary, const fs::path& dir) {
  page.heading("Run");
  std::vector<std::pair<std::string, std::string>> rows = {{"folder", dir.string()}};
  for (const char* key :
       {"protocol", "status", "stop_reason", "particles", "steps", "simulated_time_s",
        "wall_seconds", "threads", "seed", "time_step_s", "inertial_mass_scale", "neighbour_builds",
        "particle_steps_per_second", "mix_file"}) {
    if (summary.contains(key)) rows.emplace_back(key, formatValue(summary[key]));
  }
  page.keyValues(rows);
  const std::string status = summary.value("status", "");
  if (status != "done") {
    page.warning(
        fmt::format("The run ended with status '{}' (stop reason '{}'): the results "
                    "below are what it wrote before it stopped.",
                    status, formatValue(summary.value("stop_reason", json()))));
  }
  const json quasi = summary.value("quasi_static", json::object());
  if (quasi.contains("passed") && quasi["passed"].is_boolean() && !quasi["passed"].get<bool>()) {
    page.warning(
        "The quasi-static check failed: the inertial number or the kinetic energy to "
        "wall work went above its limit, so inertia, not the mix, may have set the "
        "density (see the monitors below and log.txt).");
  }
  const json warnings = summary.value("warnings", json::object());
  if (numberAt(warnings, "count").value_or(0) > 0) {
    page.warning(
        fmt::format("{} warning(s) in log.txt, by kind below.", formatValue(warnings["count"])));
    std::vector<std::vector<std::string>> kinds;
    for (const auto& kind : warnings.value("kinds", json::array())) {
      kinds.push_back(
          {formatValue(kind.value("kind", json())), formatValue(kind.value("key", json())),
           formatValue(kind.value("count", json())), formatValue(kind.value("first", json()))});
    }
    page.table({"kind", "key", "count", "first message"}, kinds);
  }
}

// The SGC's printout: the state at N_ini, N_des, N_max and at the end; other protocols show
// their start and end.
void addResults(HtmlPage& page, const json& summary) {
  page.heading("Results");
  const std::vector<std::string> columns = {"cycle",          "height_mm",    "gmm_pct",
                                            "air_voids_pct",  "pressure_kPa", "inertial_number",
                                            "kinetic_to_work"};
  std::vector<std::string> header = {"point"};
  header.insert(header.end(), columns.begin(), columns.end());
  std::vector<std::vector<std::string>> rows;
  for (const char* point : {"start", "n_ini", "n_des", "n_max", "final"}) {
    if (!summary.contains(point) || !summary[point].is_object()) continue;
    std::vector<std::string> row = {point};
    for (const auto& c : columns) row.push_back(formatNumber(numberAt(summary[point], c)));
    rows.push_back(row);
  }
  page.table(header, rows);
  page.paragraph(
      "%Gmm and air voids from the specimen height, as SGC software reports them "
      "(eq. 4-1 with the mix's fine aggregate and binder); pressure on the platen.");
}

void addLabComparison(HtmlPage& page, const io::CsvTable& curve, const io::LabCurve& lab) {
  const auto misfit = analysis::compactionMisfit(curve.column("cycle"), curve.column("gmm_pct"),
                                                 lab.gyrations, lab.gmm_pct);
  page.subheading("Against the laboratory curve");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < lab.gyrations.size(); ++k) {
    const double v = misfit.virtual_gmm_pct[k];
    rows.push_back(
        {formatNumber(lab.gyrations[k]), formatNumber(lab.gmm_pct[k]),
         formatNumber(std::isfinite(v) ? std::optional(v) : std::nullopt),
         formatNumber(std::isfinite(v) ? std::optional(v - lab.gmm_pct[k]) : std::nullopt, 3)});
  }
  page.table({"gyrations", "laboratory %Gmm", "virtual %Gmm", "virtual − laboratory"}, rows);
  page.paragraph(
      fmt::format("Root mean square difference {} points of %Gmm over {} of {} "
                  "readings (readings beyond the virtual curve are left out).",
                  formatNumber(misfit.rms_gmm_pct, 3), misfit.covered, lab.gyrations.size()));
}

void addCurveSections(HtmlPage& page, const fs::path& dir, const json& summary,
                      const io::LabCurve* lab) {
  if (!fs::exists(dir / "curve.csv")) {
    page.warning("No curve.csv in this folder.");
    return;
  }
  const io::CsvTable curve = io::CsvTable::read((dir / "curve.csv").string());
  if (curve.rows() == 0) {
    page.warning("curve.csv has no rows yet.");
    return;
  }
  const std::string protocol = summary.value("protocol", "");
  const std::string x = cycleLabel(protocol);
  page.heading("Compaction curve");
  page.figure(compactionCurveSvg(curve, summary, lab, page.nextFigureId()),
              protocol == "sgc" ? "%Gmm against gyrations (log axis), N_ini, N_des and N_max "
                                  "marked with the limits of AASHTO M 323 for the level whose "
                                  "gyration counts the run used."
                                : "%Gmm against the protocol's cycle clock.");
  if (lab && protocol == "sgc") addLabComparison(page, curve, *lab);
  if (lab && protocol != "sgc") {
    page.warning(
        "The laboratory curve counts gyrations; this run is not a gyratory one, so "
        "the curve is drawn but not compared.");
  }
  // Heights and pressures with the protocol's own columns of the same kind beside them.
  std::vector<std::string> heights = {"height_mm"}, pressures = {"pressure_kPa"}, others;
  for (const auto& column : curve.header()) {
    if (std::find(kContractColumns.begin(), kContractColumns.end(), column) !=
        kContractColumns.end()) {
      continue;
    }
    if (column.starts_with("height")) {
      heights.push_back(column);
    } else if (column.ends_with("_kPa")) {
      pressures.push_back(column);
    } else if (column != "inertial_number" && column != "kinetic_to_work" &&
               column != "air_voids_particles_pct") {
      others.push_back(column);
    }
  }
  page.heading("Traces");
  page.figure(
      traceSvg(curve, "cycle", x, heights, "mm", "Specimen height", false, page.nextFigureId()),
      "Height of the specimen (platen or head) against the cycle clock.");
  page.figure(traceSvg(curve, "cycle", x, pressures, "kPa", "Pressure", false, page.nextFigureId()),
              "Pressure on the platen, head or plates.");
  for (const auto& column : others) {
    page.figure(traceSvg(curve, "cycle", x, {column}, column, column, false, page.nextFigureId()),
                "A column this protocol records (docs: file formats).");
  }
  if (curve.has("inertial_number") || curve.has("kinetic_to_work")) {
    page.heading("Quasi-static monitors");
    page.figure(
        traceSvg(curve, "cycle", x, {"inertial_number", "kinetic_to_work"}, "ratio",
                 "Inertial number and kinetic energy to wall work", true, page.nextFigureId()),
        "Both stay small (inertial number well below 1e-2) when inertia does not set "
        "the density: the check behind the mass scale.");
    const json quasi = summary.value("quasi_static", json::object());
    if (!quasi.empty()) page.keyValues(flatten(quasi));
  }
}

void addSettle(HtmlPage& page, const fs::path& dir, const json& summary) {
  if (!summary.contains("settle") && !fs::exists(dir / "settle" / "curve.csv")) return;
  page.heading("Settle under gravity");
  if (summary.contains("settle")) page.keyValues(flatten(summary["settle"]));
  const fs::path curvePath = dir / "settle" / "curve.csv";
  if (!fs::exists(curvePath)) return;
  const io::CsvTable curve = io::CsvTable::read(curvePath.string());
  if (curve.rows() == 0) return;
  page.figure(traceSvg(curve, "time_s", "time (s)", {"height_mm"}, "mm",
                       "Height of the loose packing while it settles", false, page.nextFigureId()),
              "Top of the packing against time, from settle/curve.csv.");
}

void addSpecimenPictures(HtmlPage& page, const fs::path& dir) {
  if (!fs::exists(dir / "specimen.csv")) return;
  page.heading("The specimen");
  try {
    const io::RunFolderSpecimen run = io::readRunFolder(dir.string());
    const auto particles = io::readSpecimenCsv(run.specimenCsv);
    page.figure(sectionSvg(particles, run.bounds, SectionPlane::vertical),
                "Spheres cut by the vertical plane through the axis, coloured by radius.");
    page.figure(sectionSvg(particles, run.bounds, SectionPlane::horizontal),
                "Spheres cut by the horizontal plane at mid-height.");
  } catch (const InputError& e) {
    page.warning(std::string("No pictures of the specimen: ") + e.what());
  }
}

void addSettings(HtmlPage& page, const fs::path& dir, const json& summary) {
  page.heading("Settings");
  std::vector<std::pair<std::string, std::string>> rows;
  for (const char* object :
       {"sgc", "vibratory", "kneading", "film", "overlap", "specimen", "program"}) {
    if (!summary.contains(object)) continue;
    const auto inner = flatten(summary[object], object);
    rows.insert(rows.end(), inner.begin(), inner.end());
  }
  page.keyValues(rows);
  if (fs::exists(dir / "scenario.toml")) {
    std::ifstream in(dir / "scenario.toml");
    page.subheading("scenario.toml");
    page.preformatted(std::string(std::istreambuf_iterator<char>(in), {}));
  }
  // The log's header says what was run, with which contact and mass scale.
  std::ifstream log(dir / "log.txt");
  std::string line, head;
  for (int k = 0; k < 6 && std::getline(log, line); ++k) head += line + "\n";
  if (!head.empty()) {
    page.subheading("log.txt (first lines)");
    page.preformatted(head);
  }
}

}  // namespace

void addRunSections(HtmlPage& page, const fs::path& runDir, const io::LabCurve* lab) {
  const json summary = io::readJsonFile((runDir / "summary.json").string());
  addOverview(page, summary, runDir);
  addResults(page, summary);
  addCurveSections(page, runDir, summary, lab);
  addSettle(page, runDir, summary);
  addSpecimenPictures(page, runDir);
  if (fs::exists(runDir / "voids.json")) {
    addVoidsSections(page, io::readJsonFile((runDir / "voids.json").string()));
  }
  addSettings(page, runDir, summary);
}

}  // namespace hmadem::report
