#pragma once
// Particle sizes from a gradation: the aggregate coarser than the cut-off sieve, band by band.
//
// A band is the aggregate passing one sieve and retained on the next (diameters between the two
// openings); its mass is the aggregate mass times the difference in percent passing. Inside a
// band, sizes are spread so that mass is uniform in log(diameter): number density ∝ d⁻³ per unit
// log d. This is the choice consistent with reading the gradation chart by log interpolation
// (gradation.hpp): the particles reproduce the interpolated curve inside the band as well as at
// its sieves, whereas uniform-in-diameter or equal-size bands would put a step in the curve.
//
// Sizes are deterministic: the count is N = round(V_band / mean sphere volume), and the k-th
// diameter is the (k + ½)/N quantile of the number distribution, so the band's particle mass
// differs from its gradation mass by less than one particle (about half of one mean particle
// plus the midpoint-rule error of the quantiles). Randomness belongs to placement, not sizes.
// Counts come from the aggregate bulk volume m/(G_sb·ρ_w), so the particles' volume is V_CA.

#include <cstddef>
#include <vector>

#include "hmadem/mix/mix_design.hpp"

namespace hmadem::mix {

struct SieveBand {
  double upper_mm = 0.0;         // sieve the band passes
  double lower_mm = 0.0;         // sieve it is retained on
  double fraction_pct = 0.0;     // % of the aggregate mass
  double mass_kg = 0.0;          // aggregate mass in the band (gradation)
  std::size_t count = 0;         // particles standing for it
  double particleMass_kg = 0.0;  // their mass at the aggregate bulk density (G_sb·ρ_w)
};

// Bands coarser than the cut-off (largest first) for `aggregateMass_kg` of aggregate of all
// sizes. The cut-off need not be a listed sieve: the band above it is read by interpolation.
std::vector<SieveBand> coarseBands(const MixDesign& mix, double aggregateMass_kg);

// Diameters (m) filling `bulkVolume_m3` between two sieve openings, largest first.
std::vector<double> bandDiameters_m(double lower_mm, double upper_mm, double bulkVolume_m3);

// All particle diameters of the bands, largest first.
std::vector<double> particleDiameters_m(const MixDesign& mix, const std::vector<SieveBand>& bands);

}  // namespace hmadem::mix
