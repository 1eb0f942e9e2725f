#pragma once
// The voids report of a virtual specimen (chapter 7 of the founding document): air voids in
// layers and regions from exact particle volumes, their heterogeneity index (eq. 7.1), and the
// files `hmadem voids` writes (voids.json, voids.csv, voids.svg), with the notes that explain a
// number the analysis cannot give (an undefined heterogeneity index, issue 15). The study's
// voids.json holds the same profile keys (voidsProfileJson) and where the specimen was taken.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "hmadem/analysis/air_void_distribution.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::io {

// What to analyse: particles, bounds, mix ratios and where they came from.
struct VoidsInput {
  std::string specimenCsv;
  analysis::SpecimenBounds bounds;
  mix::VolumeRatios ratios;
  std::string outputDir;
  int snapshot = -1;         // the run folder's snapshot analysed; -1 for its final specimen
  std::string boundsSource;  // the file the bounds came from (summary.json), "" for flags
};

// `hmadem voids RUN_DIR [--snapshot K]`: the specimen, bounds and ratios the run folder records
// (io/run_folder.hpp); the report goes into RUN_DIR, or RUN_DIR/voids_snapshot_K.
VoidsInput voidsInputOf(const std::string& runDir, int snapshot);

// What writeVoidsReport analysed and wrote.
struct VoidsResult {
  analysis::AirVoidDistribution voids;
  std::vector<std::string> files;  // voids.json, voids.csv, voids.svg
  std::vector<std::string> notes;  // undefinedIndexNotes
};

// Checks the bounds and parameters, refuses an existing voids.json unless `force`, reads the
// particles, analyses them and writes voids.json, voids.csv and voids.svg into in.outputDir.
// Throws InputError naming the file and key.
VoidsResult writeVoidsReport(const VoidsInput& in, analysis::AirVoidParameters parameters,
                             bool force);

// The keys every voids.json has, `hmadem voids`' and the study's: air_voids_pct, vertical_pct,
// lateral_pct, hi_vertical, hi_lateral and the particle counts.
nlohmann::json voidsProfileJson(const analysis::AirVoidDistribution& d);

// voids.json of `hmadem voids`: the profile, the specimen, the piece bounds, and `notes`.
nlohmann::json voidsReport(const analysis::AirVoidDistribution& d, const VoidsInput& in);
void writeVoidsCsv(const std::string& path, const analysis::AirVoidDistribution& d);
void writeVoidsPlot(const std::string& path, const analysis::AirVoidDistribution& d,
                    const analysis::SpecimenBounds& b);

// Why a heterogeneity index is undefined (NaN), one sentence for each that is, naming what to
// look at; empty when both are numbers.
std::vector<std::string> undefinedIndexNotes(const analysis::AirVoidDistribution& d,
                                             const VoidsInput& in);

}  // namespace hmadem::io
