#include "hmadem/mix/specimen.hpp"

#include <algorithm>

#include "hmadem/core/types.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {

double crossSectionArea_m2(const SpecimenTarget& specimen) {
  return specimen.shape == SpecimenShape::Cylinder
             ? 0.25 * kPi * specimen.diameter_m * specimen.diameter_m
             : specimen.length_m * specimen.width_m;
}

double moldWidth_m(const SpecimenTarget& specimen) {
  return specimen.shape == SpecimenShape::Cylinder ? specimen.diameter_m
                                                   : std::min(specimen.length_m, specimen.width_m);
}

double specimenMixMass_kg(const MixDesign& mix, const SpecimenTarget& specimen) {
  if (specimen.mass_kg) return *specimen.mass_kg;
  const double volume = crossSectionArea_m2(specimen) * specimen.height_m.value_or(0.0);
  return specificGravities(mix).gmm * kWaterDensity_kg_m3 * volume *
         (1.0 - specimen.airVoids_pct / 100.0);
}

SpecimenParticles specimenParticles(const MixDesign& mix, const SpecimenTarget& specimen) {
  SpecimenParticles s;
  s.mixMass_kg = specimenMixMass_kg(mix, specimen);
  s.aggregateMass_kg = s.mixMass_kg * (1.0 - mix.binderContent_pct / 100.0);
  s.coarseMass_kg =
      s.aggregateMass_kg * (1.0 - mix.gradation.percentPassing(mix.cutoff_mm) / 100.0);
  s.bands = coarseBands(mix, s.aggregateMass_kg);
  s.diameters_m = particleDiameters_m(mix, s.bands);
  return s;
}

}  // namespace hmadem::mix
