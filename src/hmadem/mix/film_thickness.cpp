#include "hmadem/mix/film_thickness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {

std::optional<double> aggregateSurfaceArea_m2_per_kg(const Gradation& gradation) {
  // Surface-area factors per sieve, m²/kg (2, 2, 4, 8, 14, 30, 60, 160 ft²/lb).
  constexpr std::array<std::pair<double, double>, 7> kFactors{{{4.75, 0.41},
                                                               {2.36, 0.82},
                                                               {1.18, 1.64},
                                                               {0.600, 2.87},
                                                               {0.300, 6.14},
                                                               {0.150, 12.29},
                                                               {0.075, 32.77}}};
  if (!gradation.covers(0.075)) return std::nullopt;
  double area = 0.41;  // the maximum size: all the aggregate passes it
  for (const auto& [sieve_mm, factor] : kFactors) {
    area += factor * gradation.percentPassing(sieve_mm) / 100.0;
  }
  return area;
}

std::optional<double> binderFilmThickness_um(const MixDesign& mix) {
  const std::optional<double> area = aggregateSurfaceArea_m2_per_kg(mix.gradation);
  if (!area) return std::nullopt;
  const double pbe = specificGravities(mix).effectiveBinder_pct;
  const double ps = 100.0 - mix.binderContent_pct;
  return 1000.0 * pbe / (ps * mix.gb * *area);
}

double masticShellThickness_m(const std::vector<double>& radii_m, double masticToCoarse) {
  if (radii_m.empty() || !(masticToCoarse > 0.0)) return 0.0;
  // f(t) = Σ[(R + t)³ − R³] − m ΣR³ = 3t ΣR² + 3t² ΣR + n t³ − m ΣR³, increasing for t ≥ 0.
  double s1 = 0.0, s2 = 0.0, s3 = 0.0;
  for (const double r : radii_m) {
    s1 += r;
    s2 += r * r;
    s3 += r * r * r;
  }
  const double n = static_cast<double>(radii_m.size());
  const double target = masticToCoarse * s3;
  double t = target / (3.0 * s2);  // the thin-shell estimate V_mastic / surface, above the root
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double f = 3.0 * t * s2 + 3.0 * t * t * s1 + n * t * t * t - target;
    const double slope = 3.0 * s2 + 6.0 * t * s1 + 3.0 * n * t * t;
    const double next = t - f / slope;
    if (std::abs(next - t) <= 1e-12 * t) return next;
    t = next;
  }
  return t;
}

}  // namespace hmadem::mix
