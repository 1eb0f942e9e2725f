#pragma once
// A virtual specimen read back from a run folder (DESIGN.md "Interfaces"): summary.json's
// `specimen` object gives the mold bounds and the mix ratios of eq. 4-1, specimen.csv the final
// particles, snapshots/index.csv the earlier ones with their heights. `hmadem voids` and
// `hmadem study` both read specimens this way.

#include <string>
#include <vector>

#include "hmadem/analysis/air_void_distribution.hpp"

namespace hmadem::study {

struct RunFolderSpecimen {
  std::string specimenCsv;  // particles (x_mm, y_mm, z_mm, radius_mm)
  analysis::SpecimenBounds bounds;
  mix::VolumeRatios ratios;  // eq. 4-1 ratios of the run's mix
};

// One row of snapshots/index.csv.
struct SnapshotEntry {
  int index = 0;
  double cycle = 0.0;
  double height_mm = 0.0;
  std::string specimen;  // file name inside snapshots/
};

// Every row of snapshots/index.csv (columns index, cycle, height_mm, specimen at least).
std::vector<SnapshotEntry> readSnapshotIndex(const std::string& path);

// The final specimen of `runDir` (snapshot < 0), or snapshot `snapshot` of its index with the
// height recorded there. Throws InputError naming the file and key.
RunFolderSpecimen readRunFolder(const std::string& runDir, int snapshot = -1);

// The particles of a specimen CSV, in SI units.
std::vector<analysis::SphereParticle> readSpecimenCsv(const std::string& path);

}  // namespace hmadem::study
