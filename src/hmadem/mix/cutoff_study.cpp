#include "hmadem/mix/cutoff_study.hpp"

#include "hmadem/core/types.hpp"

namespace hmadem::mix {

Volumetrics specimenVolumetrics(const MixDesign& mix, const SpecimenParticles& particles,
                                double volume_m3) {
  double solid = 0.0;
  for (double d : particles.diameters_m) solid += kPi / 6.0 * d * d * d;
  return volumetricsFromCoarseFraction(mix, solid / volume_m3);
}

CutoffStudy cutoffStudy(const MixDesign& mix, double airVoids_pct) {
  CutoffStudy study;
  study.specimen.diameter_m = kCutoffStudyDiameter_m;
  study.specimen.height_m = kCutoffStudyHeight_m;
  study.specimen.airVoids_pct = airVoids_pct;
  study.mixMass_kg = specimenMixMass_kg(mix, study.specimen);
  for (double cutoff : kCutoffStudyCutoffs_mm) {
    if (!mix.gradation.covers(cutoff) || cutoff >= mix.gradation.maximumSize_mm()) continue;
    MixDesign at = mix;
    at.cutoff_mm = cutoff;
    const SpecimenParticles p = specimenParticles(at, study.specimen);
    CutoffStudyRow row;
    row.cutoff_mm = cutoff;
    row.particles = p.diameters_m.size();
    row.coarseMass_kg = p.coarseMass_kg;
    row.ratios = volumeRatios(at);
    row.volumetrics =
        specimenVolumetrics(at, p, crossSectionArea_m2(study.specimen) * kCutoffStudyHeight_m);
    study.rows.push_back(row);
  }
  return study;
}

}  // namespace hmadem::mix
