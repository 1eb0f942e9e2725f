// Volumetrics: table 4.1 of the founding document reproduced through eq. 4-1, the volumetric
// identity V_v = 1 − G_mb/G_mm with and without binder absorption, and G_mm checks.

#include <gtest/gtest.h>

#include "hmadem/core/error.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {
namespace {

// Any gradation with the given percent passing the 2.36 mm cut-off.
MixDesign mixPassing(double pCut_pct, double binder_pct) {
  MixDesign mix;
  mix.gradation = Gradation({25, 19, 9.5, 4.75, 2.36, 0.075},
                            {100, 95, 70, 0.5 * (100 + pCut_pct) - 20, pCut_pct, 0.2 * pCut_pct});
  mix.binderContent_pct = binder_pct;
  mix.gsb = 2.65;
  mix.gb = 1.03;
  mix.cutoff_mm = 2.36;
  return mix;
}

struct Table41Row {
  double coarse, fine, binder, voids;  // volume %
};
// Table 4.1 (seed ch. 4.5.1): DEM air voids at 208 gyrations.
constexpr Table41Row kSuperpave{64.23, 22.57, 11.96, 1.24};
constexpr Table41Row kSma{67.13, 16.78, 14.04, 2.05};

// The mix design implied by a row: coarse and fine share G_sb, so P_cut = FA/(CA + FA); binder
// mass over aggregate mass = V_b·G_b / ((V_CA + V_FA)·G_sb).
MixDesign mixFromTable(const Table41Row& row) {
  const double pCut = 100.0 * row.fine / (row.coarse + row.fine);
  const double binderPerAggregate = row.binder * 1.03 / ((row.coarse + row.fine) * 2.65);
  return mixPassing(pCut, 100.0 * binderPerAggregate / (1.0 + binderPerAggregate));
}

TEST(MixVolumetrics, Table41ReproducedFromItsVolumeFractions) {
  for (const Table41Row& row : {kSuperpave, kSma}) {
    const MixDesign mix = mixFromTable(row);
    const Volumetrics v = volumetricsFromCoarseFraction(mix, row.coarse / 100.0);
    // Exact reproduction (tolerance 1e-9 %: floating point only) of FA and binder from V_CA.
    EXPECT_NEAR(v.fine_pct, row.fine, 1e-9);
    EXPECT_NEAR(v.binder_pct, row.binder, 1e-9);
    // The table's four entries are rounded to 0.01 % and sum to 100.00.
    EXPECT_NEAR(v.airVoids_pct, row.voids, 1e-9);
    EXPECT_NEAR(v.gmm_pct, 100.0 - row.voids, 1e-9);
  }
  // The implied designs (seed-figures.md "Derived"): 26 % and 20 % passing 2.36 mm, binder near
  // 5.1 % and 6.1 % (tolerance 0.05 %: the designs are quoted to 0.1 %).
  EXPECT_NEAR(mixFromTable(kSuperpave).gradation.percentPassing(2.36), 26.0, 0.05);
  EXPECT_NEAR(mixFromTable(kSuperpave).binderContent_pct, 5.1, 0.05);
  EXPECT_NEAR(mixFromTable(kSma).gradation.percentPassing(2.36), 20.0, 0.05);
  EXPECT_NEAR(mixFromTable(kSma).binderContent_pct, 6.1, 0.05);
}

TEST(MixVolumetrics, Equation4_1AndItsInverse) {
  // Table 4.1 (Superpave, 208 gyrations): CA 64.23 %, FA 22.57 %, binder 11.96 %, air voids 1.24 %.
  const VolumeRatios table41{22.57 / 64.23, 11.96 / 64.23};
  EXPECT_NEAR(airVoidsFraction(0.6423, table41), 0.0124, 1e-12);
  EXPECT_NEAR(coarseFractionAt(0.0124, table41), 0.6423, 1e-12);
  EXPECT_NEAR(airVoidsPct(0.6423 * 3.0, 3.0, table41), 1.24, 1e-10);
  EXPECT_EQ(airVoidsPct(1.0, 0.0, table41), 100.0);  // no specimen volume: nothing but voids
  EXPECT_EQ(airVoidsFraction(0.6, VolumeRatios{}), 1.0 - 0.6);  // without a mix: 1 − solids
}

TEST(MixVolumetrics, ExampleDesignsGiveTheDerivedRatios) {
  // seed-figures.md: FA/CA 0.3514 and binder/CA 0.1862 (Superpave), 0.2500 and 0.2091 (SMA).
  // FA/CA is exact for 26 % and 20 % (tolerance 5e-5: the 4-digit quotation). Binder/CA moves
  // by about 1 % for the ±0.05 % rounding of a binder content quoted as 5.1 or 6.1 %: tolerance
  // 0.002.
  const VolumeRatios superpave = volumeRatios(mixPassing(26.0, 5.1));
  EXPECT_NEAR(superpave.fine_to_coarse, 0.3514, 5e-5);
  EXPECT_NEAR(superpave.binder_to_coarse, 0.1862, 0.002);
  const VolumeRatios sma = volumeRatios(mixPassing(20.0, 6.1));
  EXPECT_NEAR(sma.fine_to_coarse, 0.2500, 5e-5);
  EXPECT_NEAR(sma.binder_to_coarse, 0.2091, 0.002);
}

// G_mb of a specimen whose coarse aggregate fills `phi` of its volume, built from masses only:
// aggregate mass = (V_CA + V_FA)·G_sb, total = aggregate·100/(100 − P_b).
double gmbFromCoarseFraction(const MixDesign& mix, double phi) {
  const double pCut = mix.gradation.percentPassing(mix.cutoff_mm);
  const double aggregate = phi / (1.0 - pCut / 100.0) * mix.gsb;
  return aggregate * 100.0 / (100.0 - mix.binderContent_pct);
}

TEST(MixVolumetrics, AirVoidsEqualOneMinusGmbOverGmm) {
  MixDesign mix = mixPassing(26.0, 5.1);
  for (std::optional<double> gmm : {std::optional<double>{}, std::optional<double>{2.48}}) {
    mix.gmm = gmm;
    const double g = specificGravities(mix).gmm;
    for (double phi : {0.55, 0.6423, 0.70}) {
      const Volumetrics v = volumetricsFromCoarseFraction(mix, phi);
      // Tolerance 1e-9 %: an identity of the volumetric relations, floating point only.
      EXPECT_NEAR(v.airVoids_pct, 100.0 * (1.0 - gmbFromCoarseFraction(mix, phi) / g), 1e-9);
      EXPECT_NEAR(v.vma_pct, v.airVoids_pct + v.binder_pct, 1e-9);
      EXPECT_NEAR(v.vfa_pct, 100.0 * (v.vma_pct - v.airVoids_pct) / v.vma_pct, 1e-9);
      EXPECT_NEAR(airVoidsPct(mix, phi * 2.0, 2.0), v.airVoids_pct, 1e-12);
    }
  }
}

TEST(MixVolumetrics, GmmWithoutAbsorptionAndAbsorbedBinder) {
  MixDesign mix = mixPassing(26.0, 5.1);
  const SpecificGravities none = specificGravities(mix);
  // 100 g of mix: 94.9 g of aggregate at 2.65, 5.1 g of binder at 1.03 → 100/40.76277.
  EXPECT_NEAR(none.gmm, 100.0 / (94.9 / 2.65 + 5.1 / 1.03), 1e-12);
  EXPECT_TRUE(none.gmmComputed);
  EXPECT_NEAR(none.absorbedBinder_pct, 0.0, 1e-12);
  EXPECT_NEAR(none.effectiveBinder_pct, 5.1, 1e-12);
  // A measured G_mm above it means absorption: G_se back-calculated and P_ba > 0.
  mix.gmm = 2.48;
  const SpecificGravities absorbed = specificGravities(mix);
  EXPECT_NEAR(94.9 / absorbed.gse + 5.1 / 1.03, 100.0 / 2.48, 1e-12);
  EXPECT_GT(absorbed.absorbedBinder_pct, 0.0);
  EXPECT_LT(absorbed.effectiveBinder_pct, 5.1);
  // Below the no-absorption value G_se < G_sb: not a real aggregate.
  mix.gmm = 2.40;
  EXPECT_THROW(specificGravities(mix), InputError);
}

}  // namespace
}  // namespace hmadem::mix
