// `hmadem voids RUN_DIR [--snapshot K]` or `hmadem voids --specimen specimen.csv --diameter-mm D
// --height-mm H ... -o DIR`: air voids of a virtual specimen in horizontal layers and concentric
// regions of equal area, from exact particle volumes, and their heterogeneity index (chapter 7 of
// the founding document, eq. 7.1; air voids by eq. 4-1). Writes voids.json, voids.csv, voids.svg.

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hmadem/analysis/air_void_distribution.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/io/svg_plot.hpp"
#include "hmadem/study/run_folder.hpp"

namespace hmadem::app {
namespace {

using analysis::SpecimenShape;
using nlohmann::json;
namespace fs = std::filesystem;
constexpr double kMm = 1e-3;

struct VoidsOptions {
  std::string runDir;
  int snapshot = -1;
  std::string specimen;
  double diameter_mm = 0.0, height_mm = 0.0, bottom_mm = 0.0, width_mm = 0.0, length_mm = 0.0;
  double fineToCoarse = 0.0, binderToCoarse = 0.0;
  int layers = 10, regions = 6;
  std::string outputDir;
  bool force = false;
  // Which flags were given (a flag overrides the run folder's summary.json).
  bool hasDiameter = false, hasWidth = false, hasLength = false, hasHeight = false;
  bool hasBottom = false, hasFine = false, hasBinder = false;
};

// What to analyse: particles, bounds, mix ratios and where they came from.
struct VoidsInput {
  std::string specimenCsv;
  analysis::SpecimenBounds bounds;
  double fineToCoarse = 0.0, binderToCoarse = 0.0;
  std::string outputDir;
};

// The run-folder contract (issue 7): summary.json's `specimen` object gives the bounds and ratios;
// the final specimen.csv, or snapshot K's specimen from snapshots/index.csv with its height.
VoidsInput fromRunDir(const VoidsOptions& o) {
  const study::RunFolderSpecimen run = study::readRunFolder(o.runDir, o.snapshot);
  VoidsInput in;
  in.specimenCsv = run.specimenCsv;
  in.bounds = run.bounds;
  in.fineToCoarse = run.fineToCoarse;
  in.binderToCoarse = run.binderToCoarse;
  in.outputDir =
      o.snapshot >= 0
          ? (fs::path(o.runDir) / ("voids_snapshot_" + std::to_string(o.snapshot))).string()
          : o.runDir;
  return in;
}

VoidsInput fromFlags(const VoidsOptions& o) {
  VoidsInput in;
  in.specimenCsv = o.specimen;
  if (o.hasDiameter == (o.hasWidth || o.hasLength)) {
    throw InputError(
        {"", "--diameter-mm", std::nullopt, "either --diameter-mm, or --width-mm and --length-mm"},
        "give one specimen shape");
  }
  if (o.hasWidth != o.hasLength) {
    throw InputError({"", o.hasWidth ? "--length-mm" : "--width-mm", std::nullopt,
                      "both --width-mm and --length-mm for a box"},
                     "missing");
  }
  if (!o.hasHeight) throw InputError({"", "--height-mm", std::nullopt, "> 0"}, "missing");
  in.bounds.shape = o.hasDiameter ? SpecimenShape::cylinder : SpecimenShape::box;
  in.bounds.diameter_m = o.diameter_mm * kMm;
  in.bounds.length_m = o.length_mm * kMm;
  in.bounds.width_m = o.width_mm * kMm;
  in.bounds.height_m = o.height_mm * kMm;
  in.bounds.bottom_m = o.bottom_mm * kMm;
  if (o.outputDir.empty())
    throw InputError({"", "-o", std::nullopt, "an output folder"}, "missing");
  in.outputDir = o.outputDir;
  return in;
}

json percents(const std::vector<analysis::AirVoidPiece>& pieces) {
  json out = json::array();
  for (const auto& p : pieces) out.push_back(100.0 * p.air_voids);
  return out;
}

json report(const analysis::AirVoidDistribution& d, const VoidsInput& in, const VoidsOptions& o) {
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
  json out = {
      {"specimen_csv", in.specimenCsv},
      {"snapshot", o.snapshot >= 0 ? json(o.snapshot) : json(nullptr)},
      {"specimen", specimen},
      {"fine_to_coarse", in.fineToCoarse},
      {"binder_to_coarse", in.binderToCoarse},
      {"air_voids_pct", 100.0 * d.air_voids},
      {"coarse_aggregate_pct", 100.0 * d.coarse_fraction},
      {"vertical_pct", percents(d.layers)},
      {"lateral_pct", percents(d.regions)},
      {"hi_vertical", d.hi_vertical},
      {"hi_lateral", d.hi_lateral},
      {"layers", d.layers.size()},
      {"regions", d.regions.size()},
      {"layer_bounds_mm", layerBounds},
      {"particles", d.particles},
      {"particles_inside", d.particles_inside},
      {"particles_partly_outside", d.particles_partly_outside},
      {"particles_outside", d.particles_outside},
      {"particle_volume_outside_mm3", d.volume_outside_m3 / (kMm * kMm * kMm)},
      {"partly_outside_rule", "a particle cut by the specimen bounds counts with its part inside"},
      {"quadrature_error_estimate_mm3", d.quadrature_error_m3 / (kMm * kMm * kMm)}};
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

void writeCsv(const std::string& path, const analysis::AirVoidDistribution& d) {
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
void writePlot(const std::string& path, const analysis::AirVoidDistribution& d,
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
  io::SvgChart chart;
  chart.title(fmt::format("Air voids: {:.2f} %, HI vertical {:.3f}, lateral {:.3f}",
                          100.0 * d.air_voids, d.hi_vertical, d.hi_lateral));
  chart.xAxis("relative position: height / specimen height, or region / outer boundary");
  chart.yAxis("air voids (%)");
  chart.xRange(0.0, 1.0);
  chart.addLine("vertical (layers, bottom to top)", zs, vs);
  chart.addLine("lateral (regions, centre to wall)", rs, ls);
  chart.write(path);
}

ExitCode runVoids(const VoidsOptions& o) {
  if (o.runDir.empty() == o.specimen.empty()) {
    throw InputError({"", "RUN_DIR", std::nullopt, "either RUN_DIR or --specimen"},
                     "give one specimen source");
  }
  VoidsInput in = o.runDir.empty() ? fromFlags(o) : fromRunDir(o);
  if (!o.runDir.empty() && (o.hasDiameter || o.hasWidth || o.hasLength)) {
    throw InputError({"", o.hasDiameter ? "--diameter-mm" : "--width-mm", std::nullopt,
                      "the mold from RUN_DIR/summary.json"},
                     "a run folder's mold cannot be changed");
  }
  if (!o.runDir.empty()) {
    if (!o.outputDir.empty()) in.outputDir = o.outputDir;
    if (o.hasBottom) in.bounds.bottom_m = o.bottom_mm * kMm;
    if (o.hasHeight) in.bounds.height_m = o.height_mm * kMm;
  }
  if (o.hasFine) in.fineToCoarse = o.fineToCoarse;
  if (o.hasBinder) in.binderToCoarse = o.binderToCoarse;
  analysis::checkSpecimenBounds(in.bounds, o.runDir.empty() ? "" : o.runDir + "/summary.json");
  analysis::AirVoidParameters parameters;
  parameters.layers = o.layers;
  parameters.regions = o.regions;
  parameters.fine_to_coarse = in.fineToCoarse;
  parameters.binder_to_coarse = in.binderToCoarse;
  analysis::checkAirVoidParameters(parameters, "");
  const fs::path out(in.outputDir);
  if (fs::exists(out / "voids.json") && !o.force) {
    throw InputError({(out / "voids.json").string(), "-o", std::nullopt, "--force to overwrite"},
                     "output exists");
  }
  const auto particles = study::readSpecimenCsv(in.specimenCsv);
  const auto d = analysis::airVoidDistribution(particles, in.bounds, parameters);
  fs::create_directories(out);
  io::writeJsonFile((out / "voids.json").string(), report(d, in, o));
  writeCsv((out / "voids.csv").string(), d);
  writePlot((out / "voids.svg").string(), d, in.bounds);
  fmt::print(
      "{} particles ({} cut by the bounds, {} outside): air voids {:.3f} %, HI vertical "
      "{:.4f}, lateral {:.4f}\nwrote {}\n",
      d.particles, d.particles_partly_outside, d.particles_outside, 100.0 * d.air_voids,
      d.hi_vertical, d.hi_lateral, (out / "voids.json").string());
  return 0;
}

}  // namespace

void addVoidsCommand(CLI::App& root, CommandRunner& runner) {
  auto* cmd = root.add_subcommand(
      "voids",
      "Air voids of a virtual specimen in horizontal layers and concentric regions of equal area, "
      "from exact particle volumes, and their heterogeneity index (eq. 7.1)");
  auto o = std::make_shared<VoidsOptions>();
  cmd->add_option("RUN_DIR", o->runDir,
                  "run folder (summary.json, specimen.csv, snapshots/); output goes there, or to "
                  "RUN_DIR/voids_snapshot_K with --snapshot");
  cmd->add_option("--snapshot", o->snapshot, "analyse snapshot K of snapshots/index.csv")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--specimen", o->specimen, "specimen CSV (x_mm, y_mm, z_mm, radius_mm, body)");
  const CLI::Validator positive(
      [](std::string& text) {
        double value = 0.0;
        return CLI::detail::lexical_cast(text, value) && value > 0.0
                   ? std::string()
                   : "must be a number > 0, not " + text;
      },
      "> 0");
  auto* diameter =
      cmd->add_option("--diameter-mm", o->diameter_mm, "cylinder diameter")->check(positive);
  auto* height = cmd->add_option("--height-mm", o->height_mm, "top minus bottom")->check(positive);
  auto* bottom = cmd->add_option("--bottom-mm", o->bottom_mm, "height of the bottom (default 0)");
  auto* width = cmd->add_option("--width-mm", o->width_mm, "box width along y")->check(positive);
  auto* length =
      cmd->add_option("--length-mm", o->length_mm, "box length along x")->check(positive);
  auto* fine =
      cmd->add_option("--fine-to-coarse", o->fineToCoarse, "V_FA/V_CA (eq. 4-1; default 0)")
          ->check(CLI::NonNegativeNumber);
  auto* binder =
      cmd->add_option("--binder-to-coarse", o->binderToCoarse, "V_binder/V_CA (eq. 4-1; default 0)")
          ->check(CLI::NonNegativeNumber);
  cmd->add_option("--layers", o->layers, "horizontal layers (default 10)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--regions", o->regions, "concentric regions of equal area (default 6)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("-o,--output", o->outputDir, "output folder");
  cmd->add_flag("--force", o->force, "overwrite an existing voids.json");
  cmd->callback([&runner, o, diameter, height, bottom, width, length, fine, binder] {
    o->hasDiameter = diameter->count() > 0;
    o->hasHeight = height->count() > 0;
    o->hasBottom = bottom->count() > 0;
    o->hasWidth = width->count() > 0;
    o->hasLength = length->count() > 0;
    o->hasFine = fine->count() > 0;
    o->hasBinder = binder->count() > 0;
    runner = [o]() -> ExitCode { return runVoids(*o); };
  });
}

}  // namespace hmadem::app
