#pragma once
// The specimen a mix file asks for: the mold cross-section and either the mix mass a laboratory
// weighs out, or a height at a target air-void content (mass = G_mm·ρ_w·A·h·(1 − V_a/100)).

#include <optional>
#include <vector>

#include "hmadem/mix/mix_design.hpp"
#include "hmadem/mix/particle_sizes.hpp"

namespace hmadem::mix {

enum class SpecimenShape { Cylinder, Box };

struct SpecimenTarget {
  SpecimenShape shape = SpecimenShape::Cylinder;
  double diameter_m = 0.150;  // cylinder mold (AASHTO T 312: 150 mm)
  double length_m = 0.305;    // box mold (APA: 305 mm)
  double width_m = 0.100;
  std::optional<double> mass_kg;   // mix mass, binder included
  std::optional<double> height_m;  // with airVoids_pct, instead of a mass
  double airVoids_pct = 4.0;       // Superpave design air voids at N_des
};

double crossSectionArea_m2(const SpecimenTarget& specimen);
// The narrowest inner width of the mold (diameter, or the smaller side of a box).
double moldWidth_m(const SpecimenTarget& specimen);

struct SpecimenParticles {
  double mixMass_kg = 0.0;
  double aggregateMass_kg = 0.0;  // all sizes
  double coarseMass_kg = 0.0;     // above the cut-off (gradation)
  std::vector<SieveBand> bands;
  std::vector<double> diameters_m;  // the simulated particles, largest first
};

double specimenMixMass_kg(const MixDesign& mix, const SpecimenTarget& specimen);
SpecimenParticles specimenParticles(const MixDesign& mix, const SpecimenTarget& specimen);

}  // namespace hmadem::mix
