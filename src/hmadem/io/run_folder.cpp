#include "hmadem/io/run_folder.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hmadem/core/error.hpp"
#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/summary_json.hpp"

namespace hmadem::io {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
constexpr double kMm = 1e-3;

double requireNumber(const json& object, const std::string& key, const std::string& file) {
  if (!object.contains(key) || !object[key].is_number()) {
    throw InputError({file, "specimen." + key, std::nullopt, "a number"},
                     "missing or not a number");
  }
  return object[key].get<double>();
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  return fields;
}

double toNumber(const std::string& text, const std::string& path, const std::string& column,
                int line) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw InputError({path, column, line, "a number"}, "is '" + text + "'");
}

}  // namespace

std::string runFile(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

json specimenJson(const SpecimenRecord& s) {
  json j;
  j["shape"] = s.shape == analysis::SpecimenShape::cylinder ? "cylinder" : "box";
  if (s.shape == analysis::SpecimenShape::cylinder) {
    j["diameter_mm"] = s.diameter_mm;
  } else {
    j["length_mm"] = s.length_mm;
    j["width_mm"] = s.width_mm;
  }
  j["bottom_mm"] = s.bottom_mm;
  j["height_mm"] = s.height_mm;
  j["fine_to_coarse"] = s.ratios.fine_to_coarse;
  j["binder_to_coarse"] = s.ratios.binder_to_coarse;
  return j;
}

SpecimenRecord readSpecimenRecord(const json& summary, const std::string& file) {
  if (!summary.contains("specimen") || !summary["specimen"].is_object()) {
    throw InputError({file, "specimen", std::nullopt, "an object"}, "missing");
  }
  const json& s = summary["specimen"];
  const std::string shape = s.value("shape", "");
  SpecimenRecord out;
  if (shape == "cylinder") {
    out.shape = analysis::SpecimenShape::cylinder;
    out.diameter_mm = requireNumber(s, "diameter_mm", file);
  } else if (shape == "box") {
    out.shape = analysis::SpecimenShape::box;
    out.length_mm = requireNumber(s, "length_mm", file);
    out.width_mm = requireNumber(s, "width_mm", file);
  } else {
    throw InputError({file, "specimen.shape", std::nullopt, "\"cylinder\" or \"box\""},
                     "is '" + shape + "'");
  }
  out.bottom_mm = requireNumber(s, "bottom_mm", file);
  out.height_mm = requireNumber(s, "height_mm", file);
  out.ratios.fine_to_coarse = requireNumber(s, "fine_to_coarse", file);
  out.ratios.binder_to_coarse = requireNumber(s, "binder_to_coarse", file);
  return out;
}

// CsvTable reads numbers only, and the vtp and specimen columns of index.csv are file names.
std::vector<SnapshotEntry> readSnapshotIndex(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, "--snapshot", std::nullopt, "a readable file"}, "cannot open");
  std::string line;
  std::vector<std::string> header;
  std::vector<SnapshotEntry> entries;
  int lineNumber = 0;
  std::size_t indexCol = 0, cycleCol = 0, heightCol = 0, specimenCol = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const auto fields = splitCsvLine(line);
    if (header.empty()) {
      header = fields;
      const auto find = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end()) {
          throw InputError({path, name, lineNumber, "a column named '" + name + "'"},
                           "column missing");
        }
        return static_cast<std::size_t>(it - header.begin());
      };
      indexCol = find("index");
      cycleCol = find("cycle");
      heightCol = find("height_mm");
      specimenCol = find("specimen");
      continue;
    }
    if (fields.size() != header.size()) {
      throw InputError({path, "", lineNumber, std::to_string(header.size()) + " fields"},
                       "row has " + std::to_string(fields.size()));
    }
    SnapshotEntry e;
    e.index = static_cast<int>(toNumber(fields[indexCol], path, "index", lineNumber));
    e.cycle = toNumber(fields[cycleCol], path, "cycle", lineNumber);
    e.height_mm = toNumber(fields[heightCol], path, "height_mm", lineNumber);
    e.specimen = fields[specimenCol];
    entries.push_back(e);
  }
  return entries;
}

std::vector<SnapshotEntry> readSnapshotIndexOf(const std::string& runDir) {
  return readSnapshotIndex((fs::path(runDir) / kSnapshotsDir / kSnapshotIndexCsv).string());
}

std::string snapshotSpecimenCsv(const std::string& runDir, const SnapshotEntry& entry) {
  return (fs::path(runDir) / kSnapshotsDir / entry.specimen).string();
}

RunFolderSpecimen readRunFolder(const std::string& runDir, int snapshot) {
  const std::string summaryPath = runFile(runDir, kSummaryJson);
  const SpecimenRecord record = readSpecimenRecord(readJsonFile(summaryPath), summaryPath);
  RunFolderSpecimen out;
  out.bounds.shape = record.shape;
  if (record.shape == analysis::SpecimenShape::cylinder) {
    out.bounds.diameter_m = record.diameter_mm * kMm;
  } else {
    out.bounds.length_m = record.length_mm * kMm;
    out.bounds.width_m = record.width_mm * kMm;
  }
  out.bounds.bottom_m = record.bottom_mm * kMm;
  out.bounds.height_m = record.height_mm * kMm;
  out.ratios = record.ratios;
  out.specimenCsv = runFile(runDir, kSpecimenCsv);
  if (snapshot >= 0) {
    const std::string indexPath = (fs::path(runDir) / kSnapshotsDir / kSnapshotIndexCsv).string();
    const auto entries = readSnapshotIndex(indexPath);
    const auto it = std::find_if(entries.begin(), entries.end(),
                                 [&](const SnapshotEntry& e) { return e.index == snapshot; });
    if (it == entries.end()) {
      throw InputError({indexPath, "--snapshot", std::nullopt, "an index listed in index.csv"},
                       "no snapshot " + std::to_string(snapshot));
    }
    out.bounds.height_m = it->height_mm * kMm;
    out.specimenCsv = snapshotSpecimenCsv(runDir, *it);
  }
  return out;
}

std::vector<analysis::SphereParticle> readSpecimenCsv(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  const auto& x = table.column("x_mm");
  const auto& y = table.column("y_mm");
  const auto& z = table.column("z_mm");
  const auto& r = table.column("radius_mm");
  std::vector<analysis::SphereParticle> particles;
  particles.reserve(table.rows());
  for (std::size_t i = 0; i < table.rows(); ++i) {
    if (!(r[i] > 0.0)) {
      throw InputError({path, "radius_mm", table.lineOf(i), "> 0"}, fmt::format("is {:g}", r[i]));
    }
    particles.push_back({Vec3(x[i], y[i], z[i]) * kMm, r[i] * kMm});
  }
  return particles;
}

}  // namespace hmadem::io
