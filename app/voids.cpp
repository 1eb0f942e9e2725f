// `hmadem voids RUN_DIR [--snapshot K]` or `hmadem voids --specimen specimen.csv --diameter-mm D
// --height-mm H ... -o DIR`: air voids of a virtual specimen in horizontal layers and concentric
// regions of equal area, from exact particle volumes, and their heterogeneity index (chapter 7 of
// the founding document, eq. 7.1; air voids by eq. 4-1). Writes voids.json, voids.csv, voids.svg.

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hmadem/analysis/air_void_distribution.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/io/voids_report.hpp"

namespace hmadem::app {
namespace {

using analysis::SpecimenShape;
constexpr double kMm = 1e-3;

struct VoidsOptions {
  std::string runDir;
  int snapshot = -1;
  std::string specimen;
  double diameter_mm = 0.0, height_mm = 0.0, bottom_mm = 0.0, width_mm = 0.0, length_mm = 0.0;
  mix::VolumeRatios ratios;
  int layers = 10, regions = 6;
  std::string outputDir;
  bool force = false;
  // Which flags were given (a flag overrides the run folder's summary.json).
  bool hasDiameter = false, hasWidth = false, hasLength = false, hasHeight = false;
  bool hasBottom = false, hasFine = false, hasBinder = false;
};

// --specimen with the bounds as flags; a run folder's come from its summary.json
// (io::voidsInputOf).
io::VoidsInput fromFlags(const VoidsOptions& o) {
  io::VoidsInput in;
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

ExitCode runVoids(const VoidsOptions& o) {
  if (o.runDir.empty() == o.specimen.empty()) {
    throw InputError({"", "RUN_DIR", std::nullopt, "either RUN_DIR or --specimen"},
                     "give one specimen source");
  }
  io::VoidsInput in = o.runDir.empty() ? fromFlags(o) : io::voidsInputOf(o.runDir, o.snapshot);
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
  if (o.hasFine) in.ratios.fine_to_coarse = o.ratios.fine_to_coarse;
  if (o.hasBinder) in.ratios.binder_to_coarse = o.ratios.binder_to_coarse;
  analysis::AirVoidParameters parameters;
  parameters.layers = o.layers;
  parameters.regions = o.regions;
  const io::VoidsResult result = io::writeVoidsReport(in, parameters, o.force);
  const analysis::AirVoidDistribution& d = result.voids;
  const auto number = [](double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : "-"; };
  fmt::print(
      "{} particles ({} cut by the bounds, {} outside): air voids {:.3f} %, HI vertical {}, "
      "lateral {}\n",
      d.particles, d.particles_partly_outside, d.particles_outside, 100.0 * d.air_voids,
      number(d.hi_vertical), number(d.hi_lateral));
  for (const std::string& note : result.notes) fmt::print("note: {}\n", note);
  fmt::print("wrote {}, {}, {}\n", result.files[0], result.files[1], result.files[2]);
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
  auto* fine = cmd->add_option("--fine-to-coarse", o->ratios.fine_to_coarse,
                               "V_FA/V_CA (eq. 4-1; default 0)")
                   ->check(CLI::NonNegativeNumber);
  auto* binder = cmd->add_option("--binder-to-coarse", o->ratios.binder_to_coarse,
                                 "V_binder/V_CA (eq. 4-1; default 0)")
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
