#include "hmadem/mix/particle_sizes.hpp"

#include <cmath>

#include "hmadem/core/types.hpp"

namespace hmadem::mix {

namespace {

// Mean of d³ for number density ∝ d⁻³ per unit ln d on [a, b]:
// ∫ d³·d⁻³ dln d / ∫ d⁻³ dln d = ln(b/a) / ((a⁻³ − b⁻³)/3).
double meanCube(double a, double b) {
  return 3.0 * std::log(b / a) / (std::pow(a, -3.0) - std::pow(b, -3.0));
}

double sphereVolume(double d) {
  return kPi / 6.0 * d * d * d;
}

}  // namespace

std::vector<SieveBand> coarseBands(const MixDesign& mix, double aggregateMass_kg) {
  const Gradation& g = mix.gradation;
  std::vector<double> bounds;  // sieve openings above the cut-off, then the cut-off
  for (double sieve : g.sieves_mm())
    if (sieve > mix.cutoff_mm * (1.0 + 1e-9)) bounds.push_back(sieve);
  bounds.push_back(mix.cutoff_mm);
  const double bulkDensity = mix.gsb * kWaterDensity_kg_m3;
  std::vector<SieveBand> bands;
  for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
    SieveBand band;
    band.upper_mm = bounds[i];
    band.lower_mm = bounds[i + 1];
    band.fraction_pct = g.percentPassing(band.upper_mm) - g.percentPassing(band.lower_mm);
    band.mass_kg = aggregateMass_kg * band.fraction_pct / 100.0;
    const auto d = bandDiameters_m(band.lower_mm, band.upper_mm, band.mass_kg / bulkDensity);
    band.count = d.size();
    for (double di : d) band.particleMass_kg += sphereVolume(di) * bulkDensity;
    bands.push_back(band);
  }
  return bands;
}

std::vector<double> bandDiameters_m(double lower_mm, double upper_mm, double bulkVolume_m3) {
  const double a = 1e-3 * lower_mm, b = 1e-3 * upper_mm;
  const double mean = sphereVolume(1.0) * meanCube(a, b);
  const auto count = static_cast<std::size_t>(std::llround(std::max(0.0, bulkVolume_m3 / mean)));
  std::vector<double> d(count);
  // Inverse of the cumulative number fraction F(d) = (a⁻³ − d⁻³)/(a⁻³ − b⁻³), taken at the
  // midpoints (k + ½)/N from the coarse end.
  const double ia = std::pow(a, -3.0), ib = std::pow(b, -3.0);
  for (std::size_t k = 0; k < count; ++k) {
    const double u = 1.0 - (static_cast<double>(k) + 0.5) / static_cast<double>(count);
    d[k] = std::pow(ia - u * (ia - ib), -1.0 / 3.0);
  }
  return d;
}

std::vector<double> particleDiameters_m(const MixDesign& mix, const std::vector<SieveBand>& bands) {
  const double bulkDensity = mix.gsb * kWaterDensity_kg_m3;
  std::vector<double> all;
  for (const SieveBand& band : bands) {
    const auto d = bandDiameters_m(band.lower_mm, band.upper_mm, band.mass_kg / bulkDensity);
    all.insert(all.end(), d.begin(), d.end());
  }
  return all;
}

}  // namespace hmadem::mix
