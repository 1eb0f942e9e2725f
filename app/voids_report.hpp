#pragma once
// The files `hmadem voids` writes (voids.json, voids.csv, voids.svg) and the notes that explain a
// number the analysis cannot give (an undefined heterogeneity index, issue 15).

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "hmadem/analysis/air_void_distribution.hpp"

namespace hmadem::app {

// What to analyse: particles, bounds, mix ratios and where they came from.
struct VoidsInput {
  std::string specimenCsv;
  analysis::SpecimenBounds bounds;
  mix::VolumeRatios ratios;
  std::string outputDir;
};

// voids.json: the specimen, the profiles, HI (eq. 7.1), the particle counts, and `notes`.
nlohmann::json voidsReport(const analysis::AirVoidDistribution& d, const VoidsInput& in,
                           int snapshot);
void writeVoidsCsv(const std::string& path, const analysis::AirVoidDistribution& d);
void writeVoidsPlot(const std::string& path, const analysis::AirVoidDistribution& d,
                    const analysis::SpecimenBounds& b);

// Why a heterogeneity index is undefined (NaN), one sentence for each that is, naming what to
// look at; empty when both are numbers.
std::vector<std::string> undefinedIndexNotes(const analysis::AirVoidDistribution& d,
                                             const VoidsInput& in);

}  // namespace hmadem::app
