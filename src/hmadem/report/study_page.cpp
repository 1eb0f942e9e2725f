#include "hmadem/report/study_page.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/io/svg_plot.hpp"
#include "hmadem/report/json_text.hpp"

namespace hmadem::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The Pearson correlations the founding document reports in tables 7.2–7.6 (vertical HI,
// lateral HI), under the factor names of examples/study-table-7-1.toml.
struct DocumentCorrelation {
  const char* factor;
  const char* table;
  double vertical_r;
  double lateral_r;
};
constexpr DocumentCorrelation kDocument[] = {{"ca_ratio", "7.2", -0.894, -0.402},
                                             {"height_mm", "7.3", 0.855, -0.384},
                                             {"mold_mm", "7.4", -0.863, -0.950},
                                             {"shape", "7.5", 0.717, 0.977},
                                             {"method", "7.6", 0.985, 0.837}};

const DocumentCorrelation* documentCorrelation(const std::string& factor) {
  for (const auto& d : kDocument) {
    if (factor == d.factor) return &d;
  }
  return nullptr;
}

// Factor columns of study.csv: those with a `<name>_code` twin.
std::vector<std::string> factorColumns(const io::CsvTextTable& table) {
  std::vector<std::string> factors;
  for (const auto& column : table.header) {
    if (table.find(column + "_code")) factors.push_back(column);
  }
  return factors;
}

double cellNumber(const std::string& text) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    return used == text.size() ? value : NAN;
  } catch (const std::exception&) {
    return NAN;
  }
}

// Columns `<prefix>0`, `<prefix>1`, ... of the table.
std::vector<std::size_t> indexedColumns(const io::CsvTextTable& table, const std::string& prefix) {
  std::vector<std::size_t> columns;
  for (int k = 0;; ++k) {
    const auto c = table.find(prefix + std::to_string(k));
    if (!c) return columns;
    columns.push_back(*c);
  }
}

// The mean profile of every level of `factor`: one line per level, against layer or region
// number (specimens of different heights compare layer by layer).
std::string profilesPerLevelSvg(const io::CsvTextTable& table, const std::string& factor,
                                const std::string& prefix, const std::string& what,
                                const std::string& id) {
  const auto columns = indexedColumns(table, prefix);
  const std::size_t fc = *table.find(factor);
  const auto status = table.find("status");
  std::map<std::string, std::pair<std::vector<double>, int>> sums;
  for (const auto& row : table.rows) {
    if (status && row[*status] != "done") continue;
    auto& [sum, count] = sums[row[fc]];
    sum.resize(columns.size(), 0.0);
    for (std::size_t k = 0; k < columns.size(); ++k) sum[k] += cellNumber(row[columns[k]]);
    ++count;
  }
  io::SvgChart chart;
  chart.clipId(id).title(fmt::format("{} per level of {}", what, factor)).size(640, 440);
  chart.xAxis(prefix == "vertical_pct_" ? "layer (1 = bottom)" : "region (1 = axis)");
  chart.yAxis("air voids (%)");
  for (const auto& [level, entry] : sums) {
    std::vector<double> xs, ys;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      xs.push_back(static_cast<double>(k + 1));
      ys.push_back(entry.first[k] / entry.second);
    }
    chart.addLine(fmt::format("{} = {} (n = {})", factor, level, entry.second), xs, ys);
  }
  return chart.svg();
}

void addFactorTable(HtmlPage& page, const io::CsvTextTable& table,
                    const std::vector<std::string>& factors) {
  std::vector<std::string> header = {"specimen"};
  header.insert(header.end(), factors.begin(), factors.end());
  for (const char* c : {"status", "take_cycle", "air_voids_pct", "hi_vertical", "hi_lateral"}) {
    if (table.find(c)) header.emplace_back(c);
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : table.rows) {
    std::vector<std::string> cells;
    for (const auto& column : header) {
      const auto c = table.find(column);
      const std::string cell = c ? row[*c] : "";
      const double value = cellNumber(cell);
      cells.push_back(std::isfinite(value) ? formatNumber(value) : cell);
    }
    rows.push_back(cells);
  }
  page.table(header, rows);
}

void addCorrelations(HtmlPage& page, const json& correlations) {
  page.heading("Correlations with the heterogeneity indices");
  std::vector<std::vector<std::string>> rows;
  for (const auto& group : correlations) {
    const auto variables = group.value("variables", json::array());
    const std::string factor = group.value("factor", "");
    const auto rOf = [&](const char* variable) -> std::string {
      for (std::size_t j = 0; j < variables.size(); ++j) {
        if (variables[j] != variable) continue;
        const json& cell = group["table"][0][j];
        return fmt::format("{} (p {})", formatNumber(numberAt(cell, "pearson_r"), 3),
                           formatNumber(numberAt(cell, "p_two_tailed"), 2));
      }
      return "–";
    };
    const DocumentCorrelation* doc = documentCorrelation(factor);
    rows.push_back({group.value("name", factor), formatNumber(numberAt(group, "n")),
                    rOf("hi_vertical"), doc ? formatNumber(doc->vertical_r, 3) : "–",
                    rOf("hi_lateral"), doc ? formatNumber(doc->lateral_r, 3) : "–",
                    doc ? doc->table : "–"});
  }
  page.table({"factor", "N", "vertical HI: r (p)", "document", "lateral HI: r (p)", "document",
              "document's table"},
             rows);
  page.paragraph(
      "Pearson r of the factor's code against each index, two-tailed p; the "
      "document's values are those of the founding dissertation (chapter 7) where "
      "the factor is one of its plan's.");
}

}  // namespace

void addStudySections(HtmlPage& page, const fs::path& studyDir) {
  const io::CsvTextTable table = io::readCsvText((studyDir / "study.csv").string());
  const auto factors = factorColumns(table);
  const auto status = table.find("status");
  std::size_t done = 0;
  for (const auto& row : table.rows) done += status && row[*status] == "done" ? 1 : 0;
  page.heading("Study");
  page.keyValues({{"folder", studyDir.string()},
                  {"specimens", std::to_string(table.rows.size())},
                  {"done", std::to_string(done)},
                  {"factors", formatValue(json(factors))}});
  if (done < table.rows.size()) {
    page.warning(fmt::format("{} of {} specimens are not done: run `hmadem study --resume`.",
                             table.rows.size() - done, table.rows.size()));
  }
  page.heading("Factor table");
  addFactorTable(page, table, factors);
  page.heading("Air-void profiles per level");
  for (const auto& factor : factors) {
    if (!indexedColumns(table, "vertical_pct_").empty()) {
      page.figure(profilesPerLevelSvg(table, factor, "vertical_pct_", "Layer air voids",
                                      page.nextFigureId()),
                  "Mean air voids of each layer over the specimens at each level.");
    }
    if (!indexedColumns(table, "lateral_pct_").empty()) {
      page.figure(profilesPerLevelSvg(table, factor, "lateral_pct_", "Region air voids",
                                      page.nextFigureId()),
                  "Mean air voids of each concentric region over the specimens at each level.");
    }
  }
  if (fs::exists(studyDir / "correlations.json")) {
    addCorrelations(page, io::readJsonFile((studyDir / "correlations.json").string()));
  }
  if (fs::exists(studyDir / "plan.toml")) {
    std::ifstream in(studyDir / "plan.toml");
    page.heading("Plan");
    page.preformatted(std::string(std::istreambuf_iterator<char>(in), {}));
  }
}

}  // namespace hmadem::report
