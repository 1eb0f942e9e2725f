#pragma once
// Mix volumetrics and the founding document's air voids from the simulated coarse aggregate.
//
// Eq. 4-1 (seed ch. 4.5): V_v = 1 − V_CA − V_FA − V_asphalt, with fine aggregate and binder
// filling the voids between coarse particles in proportion to the mix design:
//   V_FA / V_CA = P_cut / (100 − P_cut)           (coarse and fine share G_sb, so bulk volumes
//                                                   are in the ratio of masses; P_cut = % passing
//                                                   the cut-off sieve)
//   V_be / V_CA = (P_be / G_b) / (P_s·(1 − P_cut/100) / G_sb)
// where P_s = 100 − P_b and P_be is the effective (not absorbed) binder, % of mix mass. Absorbed
// binder sits inside the aggregate's bulk volume, so it takes no room between particles; with
// it, V_v equals 1 − G_mb/G_mm exactly. The seed counts all binder (no absorption), which is what
// hmadem does when G_mm is not given:
//   G_mm absent → G_se = G_sb (no absorption), G_mm = 100 / (P_s/G_se + P_b/G_b)   (AI MS-2)
//   G_mm given  → G_se = P_s / (100/G_mm − P_b/G_b),
//                 P_ba = 100·G_b·(G_se − G_sb)/(G_sb·G_se) (% of aggregate mass),
//                 P_be = P_b − P_ba·P_s/100
// Then VMA = 1 − V_CA − V_FA, VFA = V_be/VMA, %G_mm = 100 − V_v.

#include "hmadem/mix/mix_design.hpp"

namespace hmadem::mix {

// The ratios of eq. 4-1, the one struct of them: the mix reader computes them, the scenario
// carries them, summary.json's `specimen` object stores them (`fine_to_coarse`,
// `binder_to_coarse`), and the protocols' curve, `hmadem voids` and the study read them. Both are
// 0 without a mix, so that the air voids are 1 − solid fraction.
struct VolumeRatios {
  double fine_to_coarse = 0.0;    // V_FA / V_CA
  double binder_to_coarse = 0.0;  // V_be / V_CA (effective binder)
};

// Eq. 4-1 as fractions of the specimen volume: V_v = 1 − V_CA·(1 + V_FA/V_CA + V_be/V_CA), where
// V_CA is the solid fraction of the simulated (coarse) particles. The one place it is computed.
double airVoidsFraction(double coarseFraction, const VolumeRatios& ratios);
// Eq. 4-1 solved for V_CA: the solid fraction of the simulated particles at air voids V_v.
double coarseFractionAt(double airVoidsFraction, const VolumeRatios& ratios);

struct SpecificGravities {
  double gmm = 0.0;
  double gse = 0.0;                  // effective specific gravity of the aggregate
  double absorbedBinder_pct = 0.0;   // P_ba, % by mass of aggregate
  double effectiveBinder_pct = 0.0;  // P_be, % by mass of mix
  bool gmmComputed = false;          // true when G_mm came from the no-absorption assumption
};

//   G_se given  → G_mm = 100 / (P_s/G_se + P_b/G_b) unless given too; absorption as above.
// Throws InputError (key "gmm" or "gse") when G_se < G_sb (negative absorption).
SpecificGravities specificGravities(const MixDesign& mix);
VolumeRatios volumeRatios(const MixDesign& mix);

struct Volumetrics {
  double airVoids_pct = 0.0;  // V_v, eq. 4-1
  double gmm_pct = 0.0;       // density as % of G_mm
  double vma_pct = 0.0;       // voids in mineral aggregate
  double vfa_pct = 0.0;       // voids filled with asphalt (effective binder / VMA)
  double coarse_pct = 0.0, fine_pct = 0.0, binder_pct = 0.0;  // V_CA, V_FA, V_be, % of total
};

// Volumetrics of a specimen whose coarse aggregate (the simulated particles) takes
// `coarseFraction` of its total volume, by eq. 4-1.
Volumetrics volumetricsFromCoarseFraction(const MixDesign& mix, double coarseFraction);

// Air voids % by eq. 4-1 from the solid volume of the simulated particles and the specimen's
// total (mold) volume, any consistent unit; 100 when the specimen has no volume.
double airVoidsPct(double coarseAggregateVolume, double specimenVolume, const VolumeRatios& ratios);
double airVoidsPct(const MixDesign& mix, double coarseAggregateVolume, double specimenVolume);

}  // namespace hmadem::mix
