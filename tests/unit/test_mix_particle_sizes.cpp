// Particle sizes from a gradation: each band's mass to within one particle, sizes inside their
// band and spread uniformly in log size, and mass balance of a specimen (particles + mastic).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hmadem/core/types.hpp"

#include "hmadem/mix/particle_sizes.hpp"
#include "hmadem/mix/specimen.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {
namespace {

MixDesign superpave19(double cutoff_mm) {
  MixDesign mix;
  mix.gradation = Gradation({25, 19, 12.5, 9.5, 4.75, 2.36, 1.18, 0.6, 0.3, 0.15, 0.075},
                            {100, 95, 80, 68, 42, 26, 18, 13, 9, 6, 4.5});
  mix.binderContent_pct = 5.1;
  mix.cutoff_mm = cutoff_mm;
  return mix;
}

double sphereMass(double d, const MixDesign& mix) {
  return kPi / 6.0 * d * d * d * mix.gsb * kWaterDensity_kg_m3;
}

TEST(MixParticleSizes, EachBandWithinOneParticleAndInsideItsSieves) {
  for (double cutoff : {9.5, 4.75, 2.36, 1.18, 3.0}) {  // 3.0: a cut-off between sieves
    const MixDesign mix = superpave19(cutoff);
    const double aggregate_kg = 4.5;
    const auto bands = coarseBands(mix, aggregate_kg);
    double bandsMass = 0.0;
    for (const SieveBand& b : bands) {
      const auto d = bandDiameters_m(b.lower_mm, b.upper_mm, b.mass_kg / (mix.gsb * 997.05));
      ASSERT_EQ(d.size(), b.count);
      for (double di : d) {
        EXPECT_GE(di, 1e-3 * b.lower_mm);
        EXPECT_LE(di, 1e-3 * b.upper_mm);
      }
      // "To within one particle": the largest particle the band can hold.
      EXPECT_LE(std::abs(b.particleMass_kg - b.mass_kg), sphereMass(1e-3 * b.upper_mm, mix))
          << b.upper_mm << "-" << b.lower_mm;
      bandsMass += b.mass_kg;
    }
    // Mass balance: the bands hold exactly the aggregate retained on the cut-off (1e-12 rel.).
    const double retained = aggregate_kg * (1.0 - mix.gradation.percentPassing(cutoff) / 100.0);
    EXPECT_NEAR(bandsMass, retained, 1e-12 * retained) << cutoff;
    EXPECT_DOUBLE_EQ(bands.back().lower_mm, cutoff);
  }
}

TEST(MixParticleSizes, MassUniformInLogSizeInsideABand) {
  // 2.36–4.75 mm, 1 kg: thousands of particles. Half the band's log width holds half its mass.
  // Tolerance 0.5 %: one particle is ~1e-4 of the band and the quantiles are exact otherwise.
  const auto d = bandDiameters_m(2.36, 4.75, 1.0 / (2.65 * 997.05));
  const double split = 1e-3 * std::sqrt(2.36 * 4.75);
  double below = 0.0, total = 0.0;
  for (double di : d) {
    total += di * di * di;
    if (di < split) below += di * di * di;
  }
  EXPECT_GT(d.size(), 1000u);
  EXPECT_NEAR(below / total, 0.5, 0.005);
}

TEST(MixParticleSizes, SpecimenAtTargetAirVoidsRoundTripsThroughEq41) {
  // A 150 mm × 115 mm specimen at 4 % air voids: its particles' volume, put back into eq. 4-1,
  // must give 4 % again. Tolerance: one particle per band, as a fraction of the specimen volume,
  // times (1 + V_FA/V_CA + V_b/V_CA).
  for (double cutoff : {9.5, 4.75, 2.36, 1.18}) {
    const MixDesign mix = superpave19(cutoff);
    SpecimenTarget specimen;
    specimen.height_m = 0.115;
    specimen.airVoids_pct = 4.0;
    const SpecimenParticles p = specimenParticles(mix, specimen);
    const double volume = crossSectionArea_m2(specimen) * 0.115;
    double particles = 0.0, slack = 0.0;
    for (double di : p.diameters_m) particles += kPi / 6.0 * di * di * di;
    for (const SieveBand& b : p.bands) slack += kPi / 6.0 * std::pow(1e-3 * b.upper_mm, 3.0);
    const VolumeRatios r = volumeRatios(mix);
    const double tolerance = 100.0 * slack / volume * (1.0 + r.fine_to_coarse + r.binder_to_coarse);
    EXPECT_NEAR(airVoidsPct(mix, particles, volume), 4.0, tolerance) << cutoff;
    // Mass balance of the specimen: particles + fine aggregate + binder = mix mass.
    const double fine = p.aggregateMass_kg - p.coarseMass_kg;
    const double binder = p.mixMass_kg * mix.binderContent_pct / 100.0;
    EXPECT_NEAR(p.coarseMass_kg + fine + binder, p.mixMass_kg, 1e-12 * p.mixMass_kg);
    std::printf("cut-off %.2f mm: %zu particles, mix %.1f g\n", cutoff, p.diameters_m.size(),
                1e3 * p.mixMass_kg);
  }
}

}  // namespace
}  // namespace hmadem::mix
