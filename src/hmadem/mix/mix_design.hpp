#pragma once
// A mix design as the simulation needs it (DESIGN.md "Mixtures and volumetrics"): the aggregate
// gradation, binder content, specific gravities and the cut-off sieve that splits simulated
// particles (coarser) from mastic (finer). Specific gravities are relative to water at 25 °C
// (AASHTO T 84/T 85/T 209 test temperature).

#include <optional>

#include "hmadem/mix/gradation.hpp"

namespace hmadem::mix {

// Density of water at 25 °C, kg/m³: turns specific gravities into densities.
inline constexpr double kWaterDensity_kg_m3 = 997.05;

struct MixDesign {
  Gradation gradation;
  double binderContent_pct = 5.0;  // P_b, % by mass of total mix (0–15)
  double gsb = 2.65;               // bulk specific gravity of the aggregate (coarse and fine)
  double gb = 1.03;                // specific gravity of the binder
  std::optional<double> gmm;       // theoretical maximum specific gravity; computed when absent
  std::optional<double> gse;       // effective specific gravity of the aggregate, when given
  // False when the mix design gave G_se or G_mm but no G_sb: gsb is then set to G_se (no
  // absorbed binder) and VMA, VFA, absorption and the dust proportion cannot be computed.
  bool gsbKnown = true;
  double cutoff_mm = 2.36;  // sieve below which aggregate is mastic, not particles
  // Density given to simulated particles, kg/m³; their sizes and counts come from the aggregate
  // bulk volume (mass / (G_sb·ρ_w)) regardless, so that V_CA in eq. 4-1 is the aggregate's.
  double particleDensity_kg_m3 = 2.65 * kWaterDensity_kg_m3;
};

}  // namespace hmadem::mix
