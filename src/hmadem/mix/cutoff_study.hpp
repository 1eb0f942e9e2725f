#pragma once
// The founding document's cut-off study (ch. 4): the same mix in its standard 150 mm × 115 mm
// specimen at the target air voids, cut at 9.5, 4.75, 2.36 and 1.18 mm: how many particles each
// cut-off simulates and the eq. 4-1 ratios and air voids they give. `hmadem mix` reports it.

#include <cstddef>
#include <vector>

#include "hmadem/mix/mix_design.hpp"
#include "hmadem/mix/specimen.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {

// Cut-offs of the founding document's cut-off study and its standard specimen.
inline const std::vector<double> kCutoffStudyCutoffs_mm{9.5, 4.75, 2.36, 1.18};
inline constexpr double kCutoffStudyDiameter_m = 0.150;
inline constexpr double kCutoffStudyHeight_m = 0.115;

// Volumetrics of a specimen of total volume `volume_m3` from the volume of its simulated
// particles (eq. 4-1).
Volumetrics specimenVolumetrics(const MixDesign& mix, const SpecimenParticles& particles,
                                double volume_m3);

struct CutoffStudyRow {
  double cutoff_mm = 0.0;
  std::size_t particles = 0;
  double coarseMass_kg = 0.0;
  VolumeRatios ratios;
  Volumetrics volumetrics;  // of the specimen's particles
};

struct CutoffStudy {
  SpecimenTarget specimen;  // 150 mm × 115 mm at the air voids asked for
  double mixMass_kg = 0.0;
  std::vector<CutoffStudyRow> rows;  // the study's cut-offs inside the gradation, coarsest first
};

CutoffStudy cutoffStudy(const MixDesign& mix, double airVoids_pct);

}  // namespace hmadem::mix
