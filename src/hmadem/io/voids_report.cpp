#include "hmadem/io/voids_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hmadem/core/error.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/io/svg_plot.hpp"

namespace hmadem::io {

using analysis::SpecimenShape;
using nlohmann::json;
namespace {
namespace fs = std::filesystem;
constexpr double kMm = 1e-3;

json percents(const std::vector<analysis::AirVoidPiece>& pieces) {
  json out = json::array();
  for (const auto& p : pieces) out.push_back(100.0 * p.air_voids);
  return out;
}

}  // namespace

namespace {

double meanAirVoidsPct(const std::vector<analysis::AirVoidPiece>& pieces) {
  double sum = 0.0;
  for (const auto& p : pieces) sum += 100.0 * p.air_voids;
  return pieces.empty() ? 0.0 : sum / static_cast<double>(pieces.size());
}

std::string undefinedNote(const char* which, const char* pieces,
                          const std::vector<analysis::AirVoidPiece>& profile,
                          const VoidsInput& in) {
  const double mean = meanAirVoidsPct(profile);
  std::string note = fmt::format(
      "HI {} undefined: eq. 7.1 divides by the mean air voids of the {}, which is {:.3g} % "
      "(not above 0)",
      which, pieces, mean);
  if (mean < 0.0) {
    note += fmt::format(
        "; negative air voids mean the specimen is denser than G_mm allows (by eq. 4-1 with "
        "fine_to_coarse {:g}, binder_to_coarse {:g}): the particles overlap or the ratios do not "
        "fit (see the run's summary.json `warnings`, or give --fine-to-coarse and "
        "--binder-to-coarse)",
        in.ratios.fine_to_coarse, in.ratios.binder_to_coarse);
  } else {
    note +=
        "; no air voids at all: check --height-mm and the ratios --fine-to-coarse, "
        "--binder-to-coarse";
  }
  return note;
}

}  // namespace

std::vector<std::string> undefinedIndexNotes(const analysis::AirVoidDistribution& d,
                                             const VoidsInput& in) {
  std::vector<std::string> notes;
  if (!std::isfinite(d.hi_vertical))
    notes.push_back(undefinedNote("vertical", "layers", d.layers, in));
  if (!std::isfinite(d.hi_lateral))
    notes.push_back(undefinedNote("lateral", "regions", d.regions, in));
  return notes;
}

json voidsProfileJson(const analysis::AirVoidDistribution& d) {
  return {{"air_voids_pct", 100.0 * d.air_voids},
          {"vertical_pct", percents(d.layers)},
          {"lateral_pct", percents(d.regions)},
          {"hi_vertical", d.hi_vertical},
          {"hi_lateral", d.hi_lateral},
          {"particles", d.particles},
          {"particles_partly_outside", d.particles_partly_outside},
          {"particles_outside", d.particles_outside}};
}

json voidsReport(const analysis::AirVoidDistribution& d, const VoidsInput& in) {
  const analysis::SpecimenBounds& b = in.bounds;
  json specimen = {{"shape", b.shape == SpecimenShape::cylinder ? "cylinder" : "box"},
                   {"bottom_mm", b.bottom_m / kMm},
                   {"height_mm", b.height_m / kMm},
                   {"volume_mm3", d.volume_m3 / (kMm * kMm * kMm)}};
  json layerBounds = json::array({d.layers.front().lower_m / kMm});
  for (const auto& l : d.layers) layerBounds.push_back(l.upper_m / kMm);
  json regionX = json::array({0.0}), regionY = json::array({0.0});
  for (const auto& r : d.regions)
    regionX.push_back(r.upper_m / kMm), regionY.push_back(r.upper_y_m / kMm);
  json out = voidsProfileJson(d);
  out.update(json{
      {"specimen_csv", in.specimenCsv},
      {"snapshot", in.snapshot >= 0 ? json(in.snapshot) : json(nullptr)},
      {"specimen", specimen},
      {"fine_to_coarse", in.ratios.fine_to_coarse},
      {"binder_to_coarse", in.ratios.binder_to_coarse},
      {"coarse_aggregate_pct", 100.0 * d.coarse_fraction},
      {"layers", d.layers.size()},
      {"regions", d.regions.size()},
      {"layer_bounds_mm", layerBounds},
      {"particles_inside", d.particles_inside},
      {"particle_volume_outside_mm3", d.volume_outside_m3 / (kMm * kMm * kMm)},
      {"partly_outside_rule", "a particle cut by the specimen bounds counts with its part inside"},
      {"quadrature_error_estimate_mm3", d.quadrature_error_m3 / (kMm * kMm * kMm)},
      {"notes", undefinedIndexNotes(d, in)}});
  if (b.shape == SpecimenShape::cylinder) {
    out["specimen"]["diameter_mm"] = b.diameter_m / kMm;
    out["region_radii_mm"] = regionX;
  } else {
    out["specimen"]["length_mm"] = b.length_m / kMm;
    out["specimen"]["width_mm"] = b.width_m / kMm;
    out["region_half_length_mm"] = regionX;
    out["region_half_width_mm"] = regionY;
  }
  return out;
}

VoidsInput voidsInputOf(const std::string& runDir, int snapshot) {
  const RunFolderSpecimen run = readRunFolder(runDir, snapshot);
  VoidsInput in;
  in.specimenCsv = run.specimenCsv;
  in.bounds = run.bounds;
  in.ratios = run.ratios;
  in.snapshot = snapshot;
  in.boundsSource = runFile(runDir, kSummaryJson);
  in.outputDir =
      snapshot >= 0 ? runFile(runDir, "voids_snapshot_" + std::to_string(snapshot)) : runDir;
  return in;
}

VoidsResult writeVoidsReport(const VoidsInput& in, analysis::AirVoidParameters parameters,
                             bool force) {
  analysis::checkSpecimenBounds(in.bounds, in.boundsSource);
  parameters.ratios = in.ratios;
  analysis::checkAirVoidParameters(parameters, "");
  const std::string jsonPath = runFile(in.outputDir, kVoidsJson);
  if (fs::exists(jsonPath) && !force) {
    throw InputError({jsonPath, "-o", std::nullopt, "--force to overwrite"}, "output exists");
  }
  VoidsResult result;
  result.voids =
      analysis::airVoidDistribution(readSpecimenCsv(in.specimenCsv), in.bounds, parameters);
  const analysis::AirVoidDistribution& d = result.voids;
  fs::create_directories(in.outputDir);
  result.files = {jsonPath, runFile(in.outputDir, kVoidsCsv), runFile(in.outputDir, kVoidsSvg)};
  writeJsonFile(result.files[0], voidsReport(d, in));
  writeVoidsCsv(result.files[1], d);
  writeVoidsPlot(result.files[2], d, in.bounds);
  result.notes = undefinedIndexNotes(d, in);
  return result;
}

void writeVoidsCsv(const std::string& path, const analysis::AirVoidDistribution& d) {
  std::string text = "kind,index,lower_mm,upper_mm,air_voids_pct,coarse_volume_mm3,volume_mm3\n";
  const auto rows = [&](const char* kind, const std::vector<analysis::AirVoidPiece>& pieces) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const auto& p = pieces[i];
      text += fmt::format("{},{},{:.6g},{:.6g},{:.8g},{:.10g},{:.10g}\n", kind, i, p.lower_m / kMm,
                          p.upper_m / kMm, 100.0 * p.air_voids, p.coarse_volume_m3 / 1e-9,
                          p.volume_m3 / 1e-9);
    }
  };
  rows("layer", d.layers);
  rows("region", d.regions);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError({path, "-o", std::nullopt, "a writable folder"}, "cannot write");
  std::fputs(text.c_str(), f);
  std::fclose(f);
}

// Both profiles on one chart against relative position: layer mid-height over the specimen
// height (0 bottom, 1 top) and region mid-boundary over the outer one (0 centre, 1 wall).
void writeVoidsPlot(const std::string& path, const analysis::AirVoidDistribution& d,
                    const analysis::SpecimenBounds& b) {
  std::vector<double> zs, vs, rs, ls;
  for (const auto& l : d.layers) {
    zs.push_back((0.5 * (l.lower_m + l.upper_m) - b.bottom_m) / b.height_m);
    vs.push_back(100.0 * l.air_voids);
  }
  for (const auto& r : d.regions) {
    rs.push_back(0.5 * (r.lower_m + r.upper_m) / d.regions.back().upper_m);
    ls.push_back(100.0 * r.air_voids);
  }
  SvgChart chart;
  const auto index = [](double v) {
    return std::isfinite(v) ? fmt::format("{:.3f}", v) : std::string("undefined");
  };
  chart.title(fmt::format("Air voids: {:.2f} %, HI vertical {}, lateral {}", 100.0 * d.air_voids,
                          index(d.hi_vertical), index(d.hi_lateral)));
  chart.xAxis("relative position: height / specimen height, or region / outer boundary");
  chart.yAxis("air voids (%)");
  chart.xRange(0.0, 1.0);
  chart.addLine("vertical (layers, bottom to top)", zs, vs);
  chart.addLine("lateral (regions, centre to wall)", rs, ls);
  chart.write(path);
}

}  // namespace hmadem::io
